#include "engine/pose/pose_classifier.h"

#include <cmath>

#include "simd/linalg_kernels.h"

namespace ubd {

Status PoseClassifier::layout(const PoseModel& model, Arena& arena) {
  const PoseModelParams& p = model.params();
  query_ = arena.allocate<float>(p.dims);
  reduced_ = arena.allocate<float>(p.rank);
  coeffs_ = arena.allocate<float>(p.atoms);
  return Status::kOk;
}

std::size_t PoseClassifier::arena_bytes(const PoseModel& model) {
  if (!model.valid()) return 0;
  Arena measure;
  PoseClassifier probe;
  probe.layout(model, measure);
  // The feature extractor's figure already carries its own alignment slack.
  return Arena::with_alignment_slack(measure.used()) + PoseFeatureExtractor::arena_bytes(model.feature_spec());
}

Status PoseClassifier::init(const PoseModel& model, Arena& arena) {
  ready_ = false;
  if (!model.valid()) return Status::kBadModel;
  if (arena.measuring()) return Status::kNullPointer;
  layout(model, arena);
  if (arena.exhausted()) return Status::kArenaTooSmall;
  const Status s = features_.init(model.feature_spec(), arena);
  if (s != Status::kOk) return s;
  model_ = &model;
  ready_ = true;
  return Status::kOk;
}

Status PoseClassifier::classify(const ImageView& frame, const Box& box, PoseResult* out) {
  if (!ready_) return Status::kNotInitialised;
  if (out == nullptr) return Status::kNullPointer;
  const Status s = features_.compute(frame, box, query_);
  if (s != Status::kOk) return s;
  return classify_features(query_, out);
}

Status PoseClassifier::classify_features(const float* features, PoseResult* out) {
  if (!ready_) return Status::kNotInitialised;
  if (features == nullptr || out == nullptr) return Status::kNullPointer;
  const PoseModelParams& p = model_->params();
  const LinalgKernels& k = linalg_kernels();
  // a = B (C y): the two products are the whole cost of the classifier.
  k.matvec(model_->projection(), p.rank, p.dims, p.dims, features, reduced_);
  k.matvec(model_->expansion(), p.atoms, p.rank, p.rank, reduced_, coeffs_);

  double l1 = 0;
  for (std::uint32_t i = 0; i < p.atoms; ++i) l1 += std::fabs(coeffs_[i]);
  const std::uint32_t* ranges = model_->class_ranges();
  int best = static_cast<int>(PoseClass::S);
  double best_score = -2.0;
  for (int c = 0; c < kPoseClassCount; ++c) {
    double sum = 0;
    for (std::uint32_t i = ranges[c]; i < ranges[c + 1]; ++i) sum += coeffs_[i];
    // A zero query (flat crop) gives a = 0: every score 0, label S (the commonest class).
    const double score = l1 > 0 ? sum / l1 : 0.0;
    out->scores[c] = static_cast<float>(score);
    if (score > best_score) {
      best_score = score;
      best = c;
    }
  }
  if (l1 <= 0) best = static_cast<int>(PoseClass::S);
  out->label = static_cast<PoseClass>(best);
  return Status::kOk;
}

}  // namespace ubd
