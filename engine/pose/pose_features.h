// Feature vector of one upper-body box: crop + resample to 64x64 grey, then either the
// multi-level HOG baseline or the ACF channels of a Table 1 set (single or multiscale),
// concatenated channel by channel (channel, cell row, cell column) and scale by scale
// (64, 32, 16 px), for a "+luv" set followed by the LUV block of the 64x64 colour crop
// (scale, channel, cell row, cell column; pose_feature_set.h), finally L2-normalised (the SRC
// dictionary columns are unit vectors, so the query is one too). The same code makes the
// training columns offline and the query at run time, so the two cannot drift.
//
// USAGE
//   PoseFeatureSpec spec{PoseFeatureKind::kGmHogLbp, true};
//   std::vector<std::uint8_t> buf(PoseFeatureExtractor::arena_bytes(spec));   // once
//   Arena arena(buf.data(), buf.size());
//   PoseFeatureExtractor fx;  fx.init(spec, arena);
//   std::vector<float> y(fx.dims());  fx.compute(frame, box, y.data());     // no allocation
// One extractor per thread.
#pragma once

#include <cstddef>
#include <cstdint>

#include "engine/channels/channels.h"
#include "engine/core/box.h"
#include "engine/core/image_view.h"
#include "engine/core/status.h"
#include "engine/pose/pose_feature_set.h"
#include "platform/arena.h"

namespace ubd {

class PoseFeatureExtractor {
 public:
  // Not copyable: a copy would share the arena blocks (a data race across threads).
  PoseFeatureExtractor() = default;
  PoseFeatureExtractor(const PoseFeatureExtractor&) = delete;
  PoseFeatureExtractor& operator=(const PoseFeatureExtractor&) = delete;

  // Bytes init() takes from an arena, plus the slack to align a buffer of any alignment.
  static std::size_t arena_bytes(const PoseFeatureSpec& spec);
  // Exactly the bytes init() takes from an already aligned arena (a multiple of 64), so a
  // caller carving several objects from one arena can add them up.
  static std::size_t layout_bytes(const PoseFeatureSpec& spec);

  Status init(const PoseFeatureSpec& spec, Arena& arena);
  // Writes dims() floats to `out`. kBadBox for boxes validate_pose_box() rejects.
  Status compute(const ImageView& frame, const Box& box, float* out);
  // Same, from an already cropped 64x64 grey image (used by tests and mirroring offline).
  // kBadConfig for a colour (+luv) set, which needs compute_from_crops.
  Status compute_from_crop(const std::uint8_t* grey64, float* out);
  // From both crops: grey 64x64 and BGR 64x64x3 (interleaved); bgr64 may be null when the
  // set has no colour block.
  Status compute_from_crops(const std::uint8_t* grey64, const std::uint8_t* bgr64, float* out);

  int dims() const { return dims_; }
  const PoseFeatureSpec& spec() const { return spec_; }
  // The 64x64 grey crop of the last compute() (for drawing/debugging).
  const std::uint8_t* last_crop() const { return crops_[0]; }
  // The 64x64x3 BGR crop of the last compute() (colour sets only, else null).
  const std::uint8_t* last_colour_crop() const { return colour_crop_; }

 private:
  Status layout(const PoseFeatureSpec& spec, Arena& arena);
  // Appends the centred, weighted LUV block (pose_feature_set.h) at dst; returns its end.
  Status append_luv(const std::uint8_t* bgr64, float* dst, float** end);

  PoseFeatureSpec spec_;
  int dims_ = 0;
  bool ready_ = false;
  std::uint8_t* crops_[kPoseScaleCount] = {};  // 64, 32, 16 px grey crops
  float* hog_scratch_ = nullptr;
  ChannelComputer channels_[kPoseScaleCount];
  std::uint8_t* colour_crop_ = nullptr;  // 64x64x3 BGR (colour sets)
  ChannelComputer luv_;                  // LUV at 64 px (colour sets)
};

}  // namespace ubd
