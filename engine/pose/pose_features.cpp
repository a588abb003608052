#include "engine/pose/pose_features.h"

#include <cmath>

#include "engine/pose/crop_resize.h"
#include "engine/pose/hog_features.h"

namespace ubd {
namespace {

int scale_count(const PoseFeatureSpec& spec) {
  if (spec.kind == PoseFeatureKind::kHog) return 1;
  return spec.multiscale ? kPoseScaleCount : 1;
}

void l2_normalise(float* v, int n) {
  double ss = 0;
  for (int i = 0; i < n; ++i) ss += static_cast<double>(v[i]) * v[i];
  if (ss <= 0) return;  // an all-flat crop stays zero; the classifier reports it
  const float inv = static_cast<float>(1.0 / std::sqrt(ss));
  for (int i = 0; i < n; ++i) v[i] *= inv;
}

}  // namespace

// init() and arena_bytes() share this one layout routine: run on a measuring arena it only
// counts, so the reported size is exactly what init() takes.
Status PoseFeatureExtractor::layout(const PoseFeatureSpec& spec, Arena& arena) {
  colour_crop_ = nullptr;  // a re-init with a grey set must not keep the old colour block
  for (int level = 0; level < kPoseScaleCount; ++level) {
    const int side = pose_scale_side(level);
    crops_[level] = arena.allocate<std::uint8_t>(static_cast<std::size_t>(side) * side);
  }
  if (spec.kind == PoseFeatureKind::kHog) {
    hog_scratch_ = arena.allocate<float>(kHogScratchFloats);
    return Status::kOk;
  }
  if (spec.luv()) {
    colour_crop_ = arena.allocate<std::uint8_t>(static_cast<std::size_t>(kPoseCropSize) * kPoseCropSize * 3);
    const ChannelConfig luv = pose_luv_channel_config();
    if (arena.measuring()) {
      arena.allocate_bytes(
          ChannelComputer::layout_bytes(luv, kPoseCropSize, kPoseCropSize, ChannelComputer::Input::kFrames));
    } else {
      const Status s = luv_.init(luv, kPoseCropSize, kPoseCropSize, arena);
      if (s != Status::kOk) return s;
    }
  }
  const ChannelConfig cfg = pose_channel_config(spec.kind);
  for (int level = 0; level < scale_count(spec); ++level) {
    const int side = pose_scale_side(level);
    if (arena.measuring()) {
      // A measuring arena cannot host a real init(): count exactly what it will take.
      arena.allocate_bytes(ChannelComputer::layout_bytes(cfg, side, side, ChannelComputer::Input::kFrames));
    } else {
      const Status s = channels_[level].init(cfg, side, side, arena);
      if (s != Status::kOk) return s;
    }
  }
  return Status::kOk;
}

std::size_t PoseFeatureExtractor::layout_bytes(const PoseFeatureSpec& spec) {
  if (!pose_feature_spec_valid(spec)) return 0;
  Arena measure;
  PoseFeatureExtractor probe;
  probe.layout(spec, measure);
  return measure.used();
}

std::size_t PoseFeatureExtractor::arena_bytes(const PoseFeatureSpec& spec) {
  const std::size_t bytes = layout_bytes(spec);
  const std::size_t total = Arena::with_alignment_slack(bytes);
  return bytes == 0 || total == Arena::kImpossible ? 0 : total;
}

Status PoseFeatureExtractor::init(const PoseFeatureSpec& spec, Arena& arena) {
  ready_ = false;
  if (!pose_feature_spec_valid(spec)) return Status::kBadConfig;
  if (arena.measuring()) return Status::kNullPointer;
  const Status s = layout(spec, arena);
  if (s != Status::kOk) return s;
  if (arena.exhausted()) return Status::kArenaTooSmall;
  spec_ = spec;
  dims_ = pose_feature_dims(spec);
  ready_ = true;
  return Status::kOk;
}

Status PoseFeatureExtractor::compute(const ImageView& frame, const Box& box, float* out) {
  if (!ready_) return Status::kNotInitialised;
  if (out == nullptr) return Status::kNullPointer;
  Status s = crop_resize_grey(frame, box, kPoseCropSize, crops_[0]);
  if (s != Status::kOk) return s;
  if (spec_.luv() && (s = crop_resize_bgr(frame, box, kPoseCropSize, colour_crop_)) != Status::kOk) return s;
  return compute_from_crops(crops_[0], colour_crop_, out);
}

Status PoseFeatureExtractor::compute_from_crop(const std::uint8_t* grey64, float* out) {
  if (ready_ && spec_.luv()) return Status::kBadConfig;
  return compute_from_crops(grey64, nullptr, out);
}

Status PoseFeatureExtractor::append_luv(const std::uint8_t* bgr64, float* dst, float** end) {
  constexpr int kCells = kPoseCropSize / kPoseShrink;  // 16
  if (bgr64 != colour_crop_)
    for (int i = 0; i < kPoseCropSize * kPoseCropSize * 3; ++i) colour_crop_[i] = bgr64[i];
  const ImageView view{colour_crop_, kPoseCropSize, kPoseCropSize, kPoseCropSize * 3, PixelFormat::kBgr8};
  ChannelPlanes planes;
  const Status s = luv_.compute(view, &planes);
  if (s != Status::kOk) return s;
  if (planes.width != kCells || planes.height != kCells || planes.channels != kPoseLuvChannels)
    return Status::kBadConfig;
  const float w = spec_.luv_weight;
  for (int level = 0; level < (spec_.multiscale ? kPoseScaleCount : 1); ++level) {
    const int pool = 1 << level, cells = kCells / pool;  // 16x16 cells of 1, 8x8 of 2x2, 4x4 of 4x4
    for (int k = 0; k < kPoseLuvChannels; ++k) {
      double mean = 0;
      for (int y = 0; y < kCells; ++y)
        for (int x = 0; x < kCells; ++x) mean += planes.at(k, y, x);
      mean /= kCells * kCells;
      for (int y = 0; y < cells; ++y)
        for (int x = 0; x < cells; ++x) {
          double sum = 0;
          for (int dy = 0; dy < pool; ++dy)
            for (int dx = 0; dx < pool; ++dx) sum += planes.at(k, y * pool + dy, x * pool + dx);
          *dst++ = static_cast<float>(w * (sum / (pool * pool) - mean));
        }
    }
  }
  *end = dst;
  return Status::kOk;
}

Status PoseFeatureExtractor::compute_from_crops(const std::uint8_t* grey64, const std::uint8_t* bgr64, float* out) {
  if (!ready_) return Status::kNotInitialised;
  if (grey64 == nullptr || out == nullptr || (spec_.luv() && bgr64 == nullptr)) return Status::kNullPointer;
  if (grey64 != crops_[0])
    for (int i = 0; i < kPoseCropSize * kPoseCropSize; ++i) crops_[0][i] = grey64[i];

  if (spec_.kind == PoseFeatureKind::kHog) {
    compute_multilevel_hog(crops_[0], hog_scratch_, out);
    l2_normalise(out, dims_);
    return Status::kOk;
  }
  float* dst = out;
  for (int level = 0; level < scale_count(spec_); ++level) {
    const int side = pose_scale_side(level);
    if (level > 0) halve_grey(crops_[level - 1], side * 2, crops_[level]);
    const ImageView view{crops_[level], side, side, side, PixelFormat::kGray8};
    ChannelPlanes planes;
    const Status s = channels_[level].compute(view, &planes);
    if (s != Status::kOk) return s;
    const int cells = side / kPoseShrink;
    // Never trust the shape blindly: writing past `out` would be the price.
    if (planes.width != cells || planes.height != cells || planes.channels != channels_[level].config().channel_count())
      return Status::kBadConfig;
    for (int k = 0; k < planes.channels; ++k)
      for (int y = 0; y < cells; ++y)
        for (int x = 0; x < cells; ++x) *dst++ = planes.at(k, y, x);
  }
  if (spec_.luv()) {
    const Status s = append_luv(bgr64, dst, &dst);
    if (s != Status::kOk) return s;
  }
  if (dst - out != dims_) return Status::kBadConfig;
  l2_normalise(out, dims_);
  return Status::kOk;
}

}  // namespace ubd
