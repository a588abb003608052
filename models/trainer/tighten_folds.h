// Choosing a calibration parameter (the kept fraction of CascadeRule::kTight, or the toolbox
// rule's rejected fraction) on training data: two-fold cross-validation over the positive crops.
// Fold of a window = (its image index / kFoldBlock) % 2, so that the rotations, mirrors and edge
// cuts of one crop, and the neighbouring crops cut from the same photograph (INRIA's
// crop001001a, ...c, ...e), stay in one fold. For each parameter value the thresholds are fitted
// on one fold's windows and the other fold's windows are scored; the two folds' figures are
// averaged.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "models/trainer/cascade_calibration.h"

namespace ubd::train {

constexpr int kFoldBlock = 16;

struct FoldFigures {
  double parameter = 0;
  double held_out_rejection = 0;       // held-out positive windows the fitted cascade rejects
  double base_held_out_rejection = 0;  // the same for the base thresholds
  double negative_pass = 0;            // negative windows passing every stage (fitted)
  double negative_mean_stages = 0;     // stages evaluated per negative window (fitted)
};

// Stage thresholds for `parameter`, fitted on positive samples `fit`.
using ThresholdFit = std::function<std::vector<float>(double parameter, const std::vector<std::size_t>& fit)>;

// positive_image[i] is the image of positive sample i; negatives may be null (then the
// negative figures stay 0).
std::vector<FoldFigures> two_fold_figures(const ScoreTraces& positives, const std::vector<int>& positive_image,
                                          const ScoreTraces* negatives, const std::vector<float>& base,
                                          const std::vector<double>& parameters, const ThresholdFit& fit, int threads);

}  // namespace ubd::train
