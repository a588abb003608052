// Soft-cascade calibration. The detector rejects a window as soon as its running score
// <= the stage threshold (-1 at every stage, as the toolbox does). Early trees alone often
// score a true upper body below -1, so a constant c is added to every leaf (the toolbox adds
// a fixed cascCal = 0.005): here c is the smallest value (at least min_offset) for which at
// most `max_rejection` of the training positives are rejected anywhere along the cascade.
#pragma once

#include <vector>

#include "models/trainer/boosted_trees.h"

namespace ubd::train {

struct CalibrationResult {
  float leaf_offset = 0;
  double positive_rejection = 0;  // fraction of positives rejected after calibration
};

// positives: sample-major rows of model.feature_count floats. Adds the offset to the model's leaves.
CalibrationResult calibrate_cascade(BoostedModel* model, const std::vector<float>& positives, double max_rejection,
                                    float min_offset, int threads);

}  // namespace ubd::train
