#include "engine/pose/pose_classifier.h"

#include <cmath>

#include "engine/pose/src_scores.h"
#include "simd/linalg_kernels.h"

namespace ubd {

Status PoseClassifier::layout(const PoseModel& model, Arena& arena) {
  const PoseModelParams& p = model.params();
  query_ = arena.allocate<float>(p.dims);
  reduced_ = arena.allocate<float>(p.rank);
  coeffs_ = arena.allocate<float>(p.atoms);
  work_ = arena.allocate<float>(p.rank);
  flipped_ = p.mirror_average ? arena.allocate<std::uint8_t>(kPoseCropSize * kPoseCropSize) : nullptr;
  flipped_colour_ = p.mirror_average && model.feature_spec().luv()
                        ? arena.allocate<std::uint8_t>(kPoseCropSize * kPoseCropSize * 3)
                        : nullptr;
  return Status::kOk;
}

std::size_t PoseClassifier::arena_bytes(const PoseModel& model) {
  if (!model.valid()) return 0;
  Arena measure;
  PoseClassifier probe;
  probe.layout(model, measure);
  // One arena, one alignment slack: the classifier's blocks, then the extractor's.
  const std::size_t total = Arena::with_alignment_slack(
      Arena::add(measure.used(), PoseFeatureExtractor::layout_bytes(model.feature_spec())));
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
  if (const std::uint8_t* colour = features_.last_colour_crop(); colour != nullptr && flipped_colour_ != nullptr) {
    for (int y = 0; y < kPoseCropSize; ++y)
      for (int x = 0; x < kPoseCropSize; ++x)
        for (int c = 0; c < 3; ++c)
          flipped_colour_[(y * kPoseCropSize + x) * 3 + c] =
              colour[(y * kPoseCropSize + kPoseCropSize - 1 - x) * 3 + c];
  }
  if ((s = features_.compute_from_crops(flipped_, flipped_colour_, query_)) != Status::kOk) return s;
  score(mirrored);
  for (int k = 0; k < kPoseClassCount; ++k) out->scores[k] = 0.5f * (direct[k] + mirrored[mirrored_pose_class(k)]);
  out->label = static_cast<PoseClass>(src_label(out->scores));
  return Status::kOk;
}

Status PoseClassifier::classify_features(const float* features, PoseResult* out) {
  if (!ready_) return Status::kNotInitialised;
  if (features == nullptr || out == nullptr) return Status::kNullPointer;
  if (features != query_)
    for (int i = 0; i < features_.dims(); ++i) query_[i] = features[i];
  score(out->scores);
  // SRC: a zero query (flat crop) gives a = 0: every score 0, label S (the commonest class);
  // linear: the scores are the bias.
  out->label = static_cast<PoseClass>(src_label(out->scores));
  return Status::kOk;
}

void PoseClassifier::score(float* scores) {
  const PoseModelParams& p = model_->params();
  const LinalgKernels& k = linalg_kernels();
  if (model_->linear()) {
    // score = W y + b: one 8 x dims product.
    k.matvec(model_->linear_weights(), kPoseClassCount, p.dims, p.dims, query_, scores);
    const float* bias = model_->linear_bias();
    for (int c = 0; c < kPoseClassCount; ++c) scores[c] += bias[c];
    return;
  }
  // a = B (C y): the two products are the whole cost of the classifier (the residual rules
  // add one product of W's size, class block by class block).
  k.matvec(model_->projection(), p.rank, p.dims, p.dims, query_, reduced_);
  k.matvec(model_->expansion(), p.atoms, p.rank, p.rank, reduced_, coeffs_);
  SrcScoreInputs in;
  in.coeffs = coeffs_;
  in.reduced = reduced_;
  in.subspace_atoms = model_->subspace_atoms();
  in.ranges = model_->class_ranges();
  in.atoms = p.atoms;
  in.rank = p.rank;
  in.query_norm2 = k.dot(query_, query_, p.dims);
  src_class_scores(model_->decision(), in, work_, scores);
}

}  // namespace ubd
