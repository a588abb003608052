// The pose experiments shared by `ubd-offline train-pose` and `ubd-offline eval-pose`: load every labelled
// source once (crops cached), pick training pools by data mix and per-class cap, train the
// two SRC variants and score a test set.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/pose/pose_feature_set.h"
#include "models/pose/pose_crops.h"
#include "models/pose/pose_metrics.h"
#include "models/pose/pose_samples.h"
#include "models/pose/src_classifier.h"
#include "models/pose/tud_multiview.h"

namespace ubd::pose {

struct MixOptions {
  bool inria = true, viper = true, mit = false;
  bool towncentre = false, grid = false, cuhk = false, threedpes = false;  // PETA sets ("peta" = all four)
  bool mirror = true;   // add the mirror image of every training crop (E<->W, ...)
  int per_class = 400;  // dictionary columns per class at most (0 = all)
  unsigned seed = 1;
};
// "inria+viper+mit+peta" (or single PETA sets towncentre, grid, cuhk, 3dpes) -> flags; false on an unknown name.
bool parse_mix(const std::string& text, MixOptions* mix);
std::string mix_name(const MixOptions& mix);

struct PoseData {
  std::vector<PoseSample> samples;  // training sources (originals and mirrors), then test samples
  CropSet crops;
  std::vector<int> labels;
  std::vector<std::size_t> test;  // indices of the evaluation samples (never mirrored)
  std::string test_name;          // "pennfudan-dev" or "tud-test"
  std::vector<long> mirror_of;    // index of each sample's mirror image (-1: none); test samples
                                  // have theirs too, used only for test-time mirroring
};

struct DataOptions {
  std::string data_root = "../shared/data";
  std::string tud_root;  // when set: train on TUD train+validate, test on TUD test
  TudClassMap tud_map = default_tud_class_map();
  int threads = 2;
  int jitter = 0;              // extra training copies per crop with the box shifted and scaled (uniform)
  float jitter_shift = 0.06f;  // +- this fraction of the side, x and y
  float jitter_scale = 0.08f;  // side x [1 - s, 1 + s]
  unsigned jitter_seed = 7;
  // > 0 sd: one extra test copy of every training crop with its box moved like a detector's
  // (normal centre offsets dx, dy in units of the side and log scale: mean, sd), for
  // cross-validation on detector-like boxes; these copies never train.
  float det_dx = 0, det_dx_sd = 0, det_dy = 0, det_dy_sd = 0, det_log_scale = 0, det_log_scale_sd = 0;
  // Geometry check: every training square scaled about its centre by train_scale and moved
  // by (train_dx, train_dy) x its side (test boxes untouched). 1, 0, 0 = DESIGN.md section 6.
  float train_scale = 1.0f, train_dx = 0.0f, train_dy = 0.0f;
  // The same for the test boxes (how much a detector box that sits off by a few % costs).
  float test_scale = 1.0f, test_dx = 0.0f, test_dy = 0.0f;
  // Resolution check: test boxes larger than this are cropped at this side first and then
  // resampled to 64 px (the training crops come from 40-50 px squares). 0 = off.
  int test_via_px = 0;
};
bool load_pose_data(const DataOptions& options, PoseData* data, std::string* error);

// Whether sample s belongs to one of the mix's sources.
bool mix_has_source(const MixOptions& mix, PoseSource source);

// Training indices for a mix: all candidates of the chosen sources (mirrors when asked),
// excluding samples whose group is in `excluded_groups`, then at most per_class per class.
std::vector<std::size_t> training_pool(const PoseData& data, const MixOptions& mix,
                                       const std::vector<int>& excluded_groups = {});

struct SolverOptions {
  LassoOptions lasso;
  bool center = false;                           // subtract the training mean before the SRC (stored in the blob)
  float power = 1.0f;                            // signed power applied to every feature first (0.5: square root)
  int pinv_rank = 0;                             // 0: full numerical rank
  double ridge = 0;                              // > 0: collaborative representation (ridge) filter instead of 1/s
  PoseDecision decision = PoseDecision::kShare;  // rule of the shipped blob (train-pose)
  bool run_lasso = true;
  bool mirror_test = false;  // also classify the flipped crop: score_k += score_mirror(k)(flipped)
  int threads = 2;
};

struct RunResult {
  std::vector<int> truth, lasso, pinv;
  int atoms = 0, rank = 0;
};
// Trains on `train`, predicts `test` (indices into data) with both solvers.
RunResult run_src(const Eigen::MatrixXf& features, const PoseData& data, const std::vector<std::size_t>& train,
                  const std::vector<std::size_t>& test, const SolverOptions& solver);

// The pose model's preprocessing, as the engine applies it: x -> sign(x)|x|^power, minus
// `mean` (when non-empty), then unit L2 norm per column.
void preprocess_columns(Eigen::MatrixXf* m, float power, const Eigen::VectorXf& mean);
Eigen::VectorXf column_mean(const Eigen::MatrixXf& m, float power, const std::vector<std::size_t>& idx);

Eigen::MatrixXf select_columns(const Eigen::MatrixXf& m, const std::vector<std::size_t>& idx);

}  // namespace ubd::pose
