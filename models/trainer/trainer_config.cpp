#include "models/trainer/trainer_config.h"

namespace ubd::train {

WindowGeometry window_geometry(WindowShape shape) {
  WindowGeometry g;
  if (shape == WindowShape::kFullBody) {
    g.object_h = 100, g.object_w = 41;
    g.padded_h = 128, g.padded_w = 64;
  } else if (shape == WindowShape::kHalfBody) {
    g.object_h = 48, g.object_w = 40;
    g.padded_h = 72, g.padded_w = 64;
  }
  return g;
}

PyramidConfig detector_pyramid(const WindowGeometry& g) {
  PyramidConfig p;
  p.per_octave = 8;
  p.octave_up = 0;
  p.approx = 7;
  p.pad_h = g.frame_pad_h;
  p.pad_w = g.frame_pad_w;
  p.min_h = g.object_h;
  p.min_w = g.object_w;
  return p;
}

bool variant_channels(char variant, ChannelConfig* out) {
  // The four channel variants: colour (none or LUV) and LBP (off or on), beside the gradient
  // magnitude and 6 orientation bins every variant has.
  struct Variant {
    char name;
    ColorMode color;
    bool lbp;
  };
  static constexpr Variant kVariants[] = {
      {'a', ColorMode::kNone, false},
      {'b', ColorMode::kLuv, false},
      {'c', ColorMode::kLuv, true},
      {'d', ColorMode::kNone, true},
  };
  for (const Variant& v : kVariants) {
    if (v.name != variant) continue;
    ChannelConfig c;
    c.grad_mag = true;
    c.orient_bins = 6;
    c.color = v.color;
    c.lbp = v.lbp;
    *out = c;
    return true;
  }
  return false;
}

}  // namespace ubd::train
