// Soft-cascade calibration: one rejection threshold per stage (tree).
//
// The detector rejects a window as soon as its running score <= the stage's threshold. The
// toolbox uses -1 everywhere (plus a small constant added to every leaf); with that rule the
// first trees alone reject true upper bodies whose early trees disagree. Here each stage t
// gets  thr_t = min(-1, min over kept positives of h_t - margin),  where h_t is the running
// score after tree t and the kept positives are all training positives except the fraction
// `max_rejection` whose traces dip lowest. So the kept positives all survive, late stages
// keep the toolbox's -1 (strong rejection, no drift of the scores), and early stages relax
// only as far as the positives require.
#pragma once

#include <vector>

#include "models/trainer/boosted_trees.h"

namespace ubd::train {

struct CalibrationResult {
  double positive_rejection = 0;  // fraction of the training positives rejected by the cascade
  float lowest_threshold = 0;     // the most lenient stage threshold
  int relaxed_stages = 0;         // stages below -1
};

// positives: sample-major rows of model.feature_count floats. Sets model->stage_thresholds.
CalibrationResult calibrate_cascade(BoostedModel* model, const std::vector<float>& positives, double max_rejection,
                                    int threads);

}  // namespace ubd::train
