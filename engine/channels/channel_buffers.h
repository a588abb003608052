// ChannelComputer's working memory (the BUFFERS of channels.h), carved by lay_out()
// (channels.cpp) and used by the strip schedule (channel_strip.cpp), and the strip geometry
// both of them derive from the configuration. Internal to engine/channels.
#pragma once

#include <cstddef>

#include "engine/channels/channels.h"
#include "engine/channels/rolling_rows.h"

namespace ubd {

struct ChannelComputer::Buffers {
  std::ptrdiff_t stride = 0;                       // floats per row of every plane below
  float* colour[3] = {nullptr, nullptr, nullptr};  // converted frame (Input::kFrames), whole frame
  float* gray = nullptr;                           // converted grey plane (Input::kFrames), whole frame
  // The rest holds a few strips' rows at a time (window_rows rows), see kStripRows below.
  int window_rows = 0;
  RollingRows smooth;        // pre-smoothed gradient input (colour planes, or the grey plane)
  RollingRows grad;          // plane 0: magnitude (raw below the strip, normalised in it),
                             // 1: orientation as acos table indices (int32, grad_hist_acos_index)
  RowStash smooth_stash;     // pre-smoothed rows a smoothing run would spoil (pre_smooth_radius rows)
  RowStash raw_mag;          // raw magnitude rows the next strip's normalisation filter reads
  int smooth_done = 0;       // frame rows [0, smooth_done) of the current image are pre-smoothed
  int grad_done = 0;         // ... and [0, grad_done) have their (raw) gradients
  float* norm = nullptr;     // triangle-filtered magnitude of one strip
  float* lbp = nullptr;      // LBP codes of one strip (in norm's memory when there is a norm plane)
  float* scratch = nullptr;  // conv_tri's row pass
  float* out = nullptr;      // aggregated channels, whole frame
};

namespace strip_geometry {

// Output rows per strip (before rounding to a multiple of shrink): small enough that a
// strip's full-resolution planes stay in cache.
constexpr int kStripRows = 64;

inline bool has_gradients(const ChannelConfig& c) { return c.grad_mag || c.orient_bins > 0; }

// Planes pre-smoothed for the gradients: the colour planes, or the grey plane without colour.
inline int smoothed_planes(const ChannelConfig& c) {
  return c.color_channels() > 0 ? c.color_channels() : (has_gradients(c) ? 1 : 0);
}

// Halo rows above/below a strip's output that each stage must produce correctly.
struct Halos {
  int mag = 0;     // rows of raw magnitude the normalisation filter reads
  int smooth = 0;  // rows of smoothed input the gradients read
  int colour = 0;  // rows of converted input the pre-smoothing reads
};

inline Halos halos_of(const ChannelConfig& c) {
  Halos h;
  h.mag = has_gradients(c) ? c.norm_radius : 0;
  h.smooth = has_gradients(c) ? h.mag + 1 : 0;
  h.colour = h.smooth + c.pre_smooth_radius;
  return h;
}

// kStripRows rounded up to a multiple of shrink (strips hold whole cells).
inline int strip_rows(const ChannelConfig& c) { return (kStripRows + c.shrink - 1) / c.shrink * c.shrink; }

}  // namespace strip_geometry
}  // namespace ubd
