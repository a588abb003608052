// Solver and decision-rule sweep of the SRC pose classifier: for each training split the
// dictionary's SVD is computed once, then every (rank, ridge lambda, decision rule) setting
// is scored from it, so a grid of settings costs little more than one of them. Used by
// `ubd-offline sweep-pose` to choose the shipped settings by VIPeR cross-validation.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "engine/pose/src_scores.h"
#include "models/pose/pose_experiment.h"
#include "models/pose/src_classifier.h"

namespace ubd::pose {

struct SweepSplit {
  std::vector<std::size_t> train, test;  // indices into PoseData
};

// The 5-fold VIPeR cross-validation of the model card: folds by person id (group % folds),
// a fold's people (both views and their mirrors) out of training, its original crops tested.
std::vector<SweepSplit> viper_cv_splits(const PoseData& data, const MixOptions& mix, int folds = 5);

struct SweepSetting {
  int rank = 100;    // 0: numerical rank
  double ridge = 0;  // 0: pseudoinverse
  PoseDecision rule = PoseDecision::kShare;
};

struct SweepResult {
  std::vector<int> truth;                        // test labels of all splits, concatenated
  std::vector<std::vector<int>> predicted;       // per setting, aligned with truth
  std::vector<std::vector<ClassScores>> scores;  // per setting, aligned with truth
};

// Bagging check: the scores of several results (same splits and settings, dictionaries
// sampled with different seeds) summed, and the labels of the sums.
SweepResult sum_sweeps(const std::vector<SweepResult>& runs);

// Every setting on every split (features: dims x samples, unit columns). With mirror_test
// the flipped crop of each test sample (data.mirror_of) is scored too and averaged.
SweepResult sweep_src(const Eigen::MatrixXf& features, const PoseData& data, const std::vector<SweepSplit>& splits,
                      const std::vector<SweepSetting>& settings, bool mirror_test);

}  // namespace ubd::pose
