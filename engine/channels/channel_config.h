// Which channels are computed and with which parameters (stored in every model blob, except
// `arithmetic`: a run-time choice, see there).
//
// Channel order is fixed: colour (L,U,V or grey), gradient magnitude M, orientation
// histograms H0..H(n-1), LBP. A disabled group is skipped, later groups move up.
#pragma once

#include <cstdint>

#include "simd/arithmetic.h"

namespace ubd {

enum class ColorMode : std::uint8_t { kNone = 0, kLuv = 1, kGray = 2 };

struct ChannelConfig {
  static constexpr int kMaxOrientBins = 32;  // ChannelComputer::check_config's bound
  // The most channels a valid configuration has (LUV, M, every histogram, LBP): what the
  // pyramid's per-level kernel call is sized for.
  static constexpr int kMaxChannels = 3 + 1 + kMaxOrientBins + 1;

  ColorMode color = ColorMode::kLuv;
  bool grad_mag = true;
  int orient_bins = 6;         // 0 disables the histogram channels
  bool lbp = false;            // rotation-invariant uniform LBP (P=8, R=1), code/9 in [0,1]
  int shrink = 4;              // aggregation block side in pixels
  int pre_smooth_radius = 1;   // triangle filter on the colour image before gradients
  int norm_radius = 5;         // triangle filter radius of the magnitude normalisation
  float norm_const = 0.005f;   // M / (S + norm_const)
  int post_smooth_radius = 1;  // triangle filter on every aggregated channel (pyramid step)
  // How the kernels take reciprocals and square roots (simd/arithmetic.h): the toolbox's own
  // approximations (bit-exact golden outputs) or portable (the same bits on every CPU and
  // ISA, no tables). Not stored in blobs: a run-time choice of the caller at init
  // (DetectorModel::set_arithmetic, `ubd detect --arith`), like the ISA.
  Arithmetic arithmetic = Arithmetic::kReference;

  int color_channels() const { return color == ColorMode::kLuv ? 3 : color == ColorMode::kGray ? 1 : 0; }
  int channel_count() const { return color_channels() + (grad_mag ? 1 : 0) + orient_bins + (lbp ? 1 : 0); }
};

// What kind of channel channel k is (selects the pyramid's lambda and padding rule).
enum class ChannelKind : std::uint8_t { kColor = 0, kMagnitude = 1, kHistogram = 2, kLbp = 3 };

inline ChannelKind channel_kind(const ChannelConfig& c, int k) {
  if (k < c.color_channels()) return ChannelKind::kColor;
  k -= c.color_channels();
  if (c.grad_mag) {
    if (k == 0) return ChannelKind::kMagnitude;
    --k;
  }
  return k < c.orient_bins ? ChannelKind::kHistogram : ChannelKind::kLbp;
}

}  // namespace ubd
