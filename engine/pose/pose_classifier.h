// Upper-body orientation of one box: features -> SRC coefficients (or the linear model) -> 8 class scores.
//
// USAGE
//   PoseModel model;  model.open(blob_bytes, blob_size);          // in place, checked
//   std::vector<std::uint8_t> buf(PoseClassifier::arena_bytes(model));
//   Arena arena(buf.data(), buf.size());
//   PoseClassifier pose;  pose.init(model, arena);
//   PoseResult r;  pose.classify(frame, box, &r);                 // no heap allocation
//   printf("%s\n", pose_class_name(r.label));
// The model (and the blob under it) must outlive the classifier. One classifier per thread.
#pragma once

#include <cstddef>

#include "engine/core/box.h"
#include "engine/core/image_view.h"
#include "engine/core/status.h"
#include "engine/pose/pose_class.h"
#include "engine/pose/pose_features.h"
#include "engine/pose/pose_model.h"
#include "platform/arena.h"

namespace ubd {

struct PoseResult {
  PoseClass label = PoseClass::S;
  // Class scores by the model's decision rule (engine/pose/src_scores.h; the share rule:
  // rho_k = sum_{i in k} a_i / |a|_1 in [-1, 1]; residual rules: minus the class residual), or
  // the linear model's w_k . y + b_k; higher is better, argmax = label.
  float scores[kPoseClassCount] = {};
};

class PoseClassifier {
 public:
  // Not copyable: a copy would share the arena blocks (a data race across threads).
  PoseClassifier() = default;
  PoseClassifier(const PoseClassifier&) = delete;
  PoseClassifier& operator=(const PoseClassifier&) = delete;

  static std::size_t arena_bytes(const PoseModel& model);

  Status init(const PoseModel& model, Arena& arena);
  // kBadBox for a box outside the frame or too small (see crop_resize.h); kBadImageSize,
  // kNullPointer, ... for a bad frame; kNotInitialised before init().
  Status classify(const ImageView& frame, const Box& box, PoseResult* out);
  // The SRC step alone on a feature vector already computed (dims() floats, L2-normalised);
  // no mirror averaging (that needs the crop).
  Status classify_features(const float* features, PoseResult* out);

  int dims() const { return features_.dims(); }

 private:
  Status layout(const PoseModel& model, Arena& arena);
  // SRC class scores of the feature vector in query_ (no label).
  void score(float* scores);

  const PoseModel* model_ = nullptr;
  PoseFeatureExtractor features_;
  float* query_ = nullptr;                  // dims
  float* reduced_ = nullptr;                // rank
  float* coeffs_ = nullptr;                 // atoms
  float* work_ = nullptr;                   // rank: a class's reconstruction (residual rules)
  std::uint8_t* flipped_ = nullptr;         // 64x64 mirrored crop (mirror_average models)
  std::uint8_t* flipped_colour_ = nullptr;  // 64x64x3 mirrored colour crop (mirror_average + LUV)
  bool ready_ = false;
};

}  // namespace ubd
