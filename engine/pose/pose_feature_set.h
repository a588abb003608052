// The feature sets of the paper's Table 1 for a 64x64 upper-body crop, and their sizes.
//
// ACF sets use 4x4 aggregation: a 64x64 crop gives 16x16 cells per channel (256 values).
//   (a) GM+HOG          = M + 6 orientation channels           7 ch -> 1792
//   (b) grey+GM+HOG     = grey + M + 6 orientation channels    8 ch -> 2048
//   (c) grey+GM+HOG+LBP = (b) + the LBP channel                9 ch -> 2304
//   (d) GM+HOG+LBP      = (a) + the LBP channel                8 ch -> 2048
// Multiscale versions concatenate the crop at 64, 32 and 16 px (16x16 + 8x8 + 4x4 = 336
// cells per channel): (a) 2352, (b) 2688, (c) 3024, (d) 2688.
// The multi-level HOG baseline: 9-bin cell histograms at 8, 16 and 32 px cells
// (64 + 16 + 4 cells) x 9 = 756.
// Colour option (not in the paper; any ACF set, name suffix "+luv"): the L, U, V channels of
// the colour crop (ACF conversion, 4x4 aggregation at 64 px), each minus its mean over the
// crop (so the global illumination and clothing colour drop out and the layout of face, hair
// and skin stays), times luv_weight; multiscale adds the same cells pooled 2x2 and 4x4 (the
// 32 and 16 px scales). 3 x 256 = 768 dims single scale, 3 x 336 = 1008 multiscale, appended
// after the set's own dims before the L2 normalisation: ms-a+luv = 2352 + 1008 = 3360.
#pragma once

#include "engine/channels/channel_config.h"

namespace ubd {

enum class PoseFeatureKind : int { kHog = 0, kGmHog = 1, kGreyGmHog = 2, kGreyGmHogLbp = 3, kGmHogLbp = 4 };
constexpr int kPoseFeatureKindCount = 5;

struct PoseFeatureSpec {
  PoseFeatureKind kind = PoseFeatureKind::kGreyGmHog;
  bool multiscale = false;  // ACF kinds only; HOG is multi-level by construction
  float luv_weight = 0.0f;  // > 0: append the centred LUV block with this weight (ACF kinds only)
  bool luv() const { return luv_weight > 0.0f; }
};

constexpr int kPoseCropSize = 64;   // every box is resampled to this square
constexpr int kPoseShrink = 4;      // ACF aggregation block
constexpr int kPoseScaleCount = 3;  // multiscale: 64, 32, 16 px
constexpr int kHogBins = 9;
constexpr int kHogLevels = 3;
constexpr int kHogCellSizes[kHogLevels] = {8, 16, 32};

inline bool pose_feature_spec_valid(const PoseFeatureSpec& s) {
  const int k = static_cast<int>(s.kind);
  if (k < 0 || k >= kPoseFeatureKindCount) return false;
  if (!(s.luv_weight >= 0.0f && s.luv_weight < 1e6f)) return false;  // also refuses NaN
  return !(s.kind == PoseFeatureKind::kHog && (s.multiscale || s.luv()));
}

constexpr int kPoseLuvChannels = 3;

// The LUV block's channel set: colour only, same aggregation as the ACF sets.
inline ChannelConfig pose_luv_channel_config() {
  ChannelConfig c;
  c.color = ColorMode::kLuv;
  c.grad_mag = false;
  c.orient_bins = 0;
  c.lbp = false;
  c.shrink = kPoseShrink;
  return c;
}

// Channel set of an ACF kind (grey input; LBP as the channels engineer defines it).
inline ChannelConfig pose_channel_config(PoseFeatureKind kind) {
  ChannelConfig c;
  c.color = (kind == PoseFeatureKind::kGreyGmHog || kind == PoseFeatureKind::kGreyGmHogLbp) ? ColorMode::kGray
                                                                                            : ColorMode::kNone;
  c.grad_mag = true;
  c.orient_bins = 6;
  c.lbp = (kind == PoseFeatureKind::kGreyGmHogLbp || kind == PoseFeatureKind::kGmHogLbp);
  c.shrink = kPoseShrink;
  return c;
}

// Side (pixels) of the crop at scale level i (0: 64, 1: 32, 2: 16).
inline int pose_scale_side(int level) { return kPoseCropSize >> level; }

inline int pose_feature_dims(const PoseFeatureSpec& s) {
  if (!pose_feature_spec_valid(s)) return 0;
  if (s.kind == PoseFeatureKind::kHog) {
    int cells = 0;
    for (int c : kHogCellSizes) cells += (kPoseCropSize / c) * (kPoseCropSize / c);
    return cells * kHogBins;
  }
  const int channels = pose_channel_config(s.kind).channel_count() + (s.luv() ? kPoseLuvChannels : 0);
  int cells = 0;
  for (int level = 0; level < (s.multiscale ? kPoseScaleCount : 1); ++level) {
    const int side = pose_scale_side(level) / kPoseShrink;
    cells += side * side;
  }
  return channels * cells;
}

// Short name used in tables, file names and on the command line: "hog", "a".."d", "ms-a".."ms-d",
// with "+luv" for the colour option ("ms-a+luv"; the weight is not part of the name).
inline const char* pose_feature_name(const PoseFeatureSpec& s) {
  static const char* const kSingle[kPoseFeatureKindCount] = {"hog", "a", "b", "c", "d"};
  static const char* const kMulti[kPoseFeatureKindCount] = {"hog", "ms-a", "ms-b", "ms-c", "ms-d"};
  static const char* const kSingleLuv[kPoseFeatureKindCount] = {"hog+luv", "a+luv", "b+luv", "c+luv", "d+luv"};
  static const char* const kMultiLuv[kPoseFeatureKindCount] = {"hog+luv", "ms-a+luv", "ms-b+luv", "ms-c+luv",
                                                               "ms-d+luv"};
  const int k = static_cast<int>(s.kind);
  if (k < 0 || k >= kPoseFeatureKindCount) return "?";
  if (s.luv()) return s.multiscale ? kMultiLuv[k] : kSingleLuv[k];
  return s.multiscale ? kMulti[k] : kSingle[k];
}

// Long description for tables: "grey+GM+HOG multiscale".
inline const char* pose_feature_description(PoseFeatureKind kind) {
  switch (kind) {
    case PoseFeatureKind::kHog: return "multi-level HOG";
    case PoseFeatureKind::kGmHog: return "(a) GM+HOG";
    case PoseFeatureKind::kGreyGmHog: return "(b) grey+GM+HOG";
    case PoseFeatureKind::kGreyGmHogLbp: return "(c) grey+GM+HOG+LBP";
    case PoseFeatureKind::kGmHogLbp: return "(d) GM+HOG+LBP";
  }
  return "?";
}

}  // namespace ubd

#include <cstring>
#include <initializer_list>

namespace ubd {
constexpr float kPoseDefaultLuvWeight = 1.0f;

// Inverse of pose_feature_name (a "+luv" name gets kPoseDefaultLuvWeight); false when unknown.
inline bool parse_pose_feature_name(const char* name, PoseFeatureSpec* out) {
  for (int k = 0; k < kPoseFeatureKindCount; ++k) {
    for (bool ms : {false, true}) {
      for (float w : {0.0f, kPoseDefaultLuvWeight}) {
        const PoseFeatureSpec s{static_cast<PoseFeatureKind>(k), ms, w};
        if (pose_feature_spec_valid(s) && std::strcmp(name, pose_feature_name(s)) == 0) {
          *out = s;
          return true;
        }
      }
    }
  }
  return false;
}
}  // namespace ubd
