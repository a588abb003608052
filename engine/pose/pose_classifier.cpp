#include "engine/pose/pose_classifier.h"

#include <cmath>

#include "simd/linalg_kernels.h"

namespace ubd {

Status PoseClassifier::layout(const PoseModel& model, Arena& arena) {
  const PoseModelParams& p = model.params();
  query_ = arena.allocate<float>(p.dims);
  reduced_ = arena.allocate<float>(p.rank);
  coeffs_ = arena.allocate<float>(p.atoms);
  flipped_ = p.mirror_average ? arena.allocate<std::uint8_t>(kPoseCropSize * kPoseCropSize) : nullptr;
  return Status::kOk;
}

std::size_t PoseClassifier::arena_bytes(const PoseModel& model) {
  if (!model.valid()) return 0;
  Arena measure;
  PoseClassifier probe;
  probe.layout(model, measure);
  // One arena, one alignment slack: the classifier's blocks, then the extractor's.
  const std::size_t total =
      Arena::with_alignment_slack(Arena::add(measure.used(), PoseFeatureExtractor::layout_bytes(model.feature_spec())));
  return total == Arena::kImpossible ? 0 : total;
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
  Status s = features_.compute(frame, box, query_);
  if (s != Status::kOk) return s;
  if (!model_->params().mirror_average) return classify_features(query_, out);

  float direct[kPoseClassCount], mirrored[kPoseClassCount];
  score(direct);
  const std::uint8_t* crop = features_.last_crop();
  for (int y = 0; y < kPoseCropSize; ++y)
    for (int x = 0; x < kPoseCropSize; ++x)
      flipped_[y * kPoseCropSize + x] = crop[y * kPoseCropSize + kPoseCropSize - 1 - x];
  if ((s = features_.compute_from_crop(flipped_, query_)) != Status::kOk) return s;
  score(mirrored);
  int best = 0;
  for (int k = 0; k < kPoseClassCount; ++k) {
    out->scores[k] = 0.5f * (direct[k] + mirrored[mirrored_pose_class(k)]);
    if (out->scores[k] > out->scores[best]) best = k;
  }
  // Both halves zero only for a structureless crop: same rule as classify_features.
  bool all_zero = true;
  for (float v : out->scores) all_zero = all_zero && v == 0.0f;
  out->label = all_zero ? PoseClass::S : static_cast<PoseClass>(best);
  return Status::kOk;
}

Status PoseClassifier::classify_features(const float* features, PoseResult* out) {
  if (!ready_) return Status::kNotInitialised;
  if (features == nullptr || out == nullptr) return Status::kNullPointer;
  if (features != query_)
    for (int i = 0; i < features_.dims(); ++i) query_[i] = features[i];
  score(out->scores);
  int best = static_cast<int>(PoseClass::S);
  float best_score = -2.0f;
  bool all_zero = true;
  for (int c = 0; c < kPoseClassCount; ++c) {
    all_zero = all_zero && out->scores[c] == 0.0f;
    if (out->scores[c] > best_score) best_score = out->scores[c], best = c;
  }
  // A zero query (flat crop) gives a = 0: every score 0, label S (the commonest class).
  out->label = all_zero ? PoseClass::S : static_cast<PoseClass>(best);
  return Status::kOk;
}

void PoseClassifier::score(float* scores) {
  const PoseModelParams& p = model_->params();
  const LinalgKernels& k = linalg_kernels();
  // a = B (C y): the two products are the whole cost of the classifier.
  k.matvec(model_->projection(), p.rank, p.dims, p.dims, query_, reduced_);
  k.matvec(model_->expansion(), p.atoms, p.rank, p.rank, reduced_, coeffs_);

  double l1 = 0;
  for (std::uint32_t i = 0; i < p.atoms; ++i) l1 += std::fabs(coeffs_[i]);
  const std::uint32_t* ranges = model_->class_ranges();
  for (int c = 0; c < kPoseClassCount; ++c) {
    double sum = 0;
    for (std::uint32_t i = ranges[c]; i < ranges[c + 1]; ++i) sum += coeffs_[i];
    scores[c] = l1 > 0 ? static_cast<float>(sum / l1) : 0.0f;
  }
}

}  // namespace ubd
