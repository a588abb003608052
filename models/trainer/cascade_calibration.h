// Soft-cascade calibration: one rejection threshold per stage (tree).
//
// The detector rejects a window as soon as its running score <= the stage's threshold. The
// toolbox uses -1 everywhere (plus a small constant added to every leaf); with that rule the
// first trees alone reject true upper bodies whose early trees disagree. Here each stage t
// gets  thr_t = min(-1, min over kept positives of h_t - margin),  where h_t is the running
// score after tree t and the kept positives are all training positives except the fraction
// `max_rejection` whose traces dip lowest. So the kept positives all survive, late stages
// keep the toolbox's -1 (strong rejection, no drift of the scores), and early stages relax
// only as far as the positives require (CascadeRule::kToolbox, the default).
//
// CascadeRule::kTight is direct backward pruning (Zhang & Viola 2007): starting from those
// thresholds, each stage threshold rises to the lowest running score of the kept positives,
// minus the margin, where the kept positives are the fraction `keep` with the highest final
// score among the positives the cascade already passes. Those kept positives all still pass,
// a negative is rejected as soon as it falls below every kept positive's trace (far earlier
// than at -1 in most stages), and the last stage drops the detections scoring below the kept
// positives. tighten_stage_thresholds() applies it to any cascade whose running scores a
// ScoreTraces gives: the trainer's model or the trees of an existing blob.
#pragma once

#include <cstddef>
#include <vector>

#include "models/trainer/boosted_trees.h"

namespace ubd::train {

struct CalibrationResult {
  double positive_rejection = 0;  // fraction of the training positives rejected by the cascade
  float lowest_threshold = 0;     // the most lenient stage threshold
  int relaxed_stages = 0;         // stages below -1
};

enum class CascadeRule { kToolbox, kTight };

// The running score of sample i after every stage of a cascade, without early rejection.
class ScoreTraces {
 public:
  virtual ~ScoreTraces() = default;
  virtual std::size_t samples() const = 0;
  virtual std::size_t stages() const = 0;
  virtual void trace(std::size_t i, float* running_scores) const = 0;  // writes stages() floats
};

// The trainer's model over sample-major feature rows (model.feature_count floats each).
class ModelTraces : public ScoreTraces {
 public:
  ModelTraces(const BoostedModel& model, const std::vector<float>& rows) : model_(model), rows_(rows) {}
  std::size_t samples() const override;
  std::size_t stages() const override { return model_.trees.size(); }
  void trace(std::size_t i, float* running_scores) const override;

 private:
  const BoostedModel& model_;
  const std::vector<float>& rows_;
};

struct ToolboxResult {
  float lowest_threshold = 0;  // the most lenient stage threshold
  int relaxed_stages = 0;      // stages below -1
};

// The CascadeRule::kToolbox thresholds (above) from any cascade's traces; `samples` (optional)
// restricts the fit to these sample indices.
ToolboxResult toolbox_stage_thresholds(const ScoreTraces& traces, double max_rejection, int threads,
                                       std::vector<float>* thresholds,
                                       const std::vector<std::size_t>* samples = nullptr);

struct TightenResult {
  std::size_t passing = 0;  // positives the base thresholds pass
  std::size_t kept = 0;     // of those, the kept ones (every one of them passes the result)
  int raised_stages = 0;    // stages whose threshold rose
};

// The CascadeRule::kTight thresholds over `base` (one per stage): keep in (0, 1]. `samples`
// (optional) restricts the fit to these sample indices. Same inputs, same thresholds, for any
// thread count.
TightenResult tighten_stage_thresholds(const ScoreTraces& traces, const std::vector<float>& base, double keep,
                                       int threads, std::vector<float>* thresholds,
                                       const std::vector<std::size_t>* samples = nullptr);

// Running-score statistics of a cascade on samples (rejected = running score <= the stage's
// threshold at some stage; mean_stages: stages evaluated per sample, the rejecting one included).
struct CascadeCost {
  std::size_t samples = 0, rejected = 0;
  double mean_stages = 0;
};
CascadeCost cascade_cost(const ScoreTraces& traces, const std::vector<float>& thresholds, int threads,
                         const std::vector<std::size_t>* samples = nullptr);

// positives: sample-major rows of model.feature_count floats. Sets model->stage_thresholds.
CalibrationResult calibrate_cascade(BoostedModel* model, const std::vector<float>& positives, double max_rejection,
                                    int threads);

}  // namespace ubd::train
