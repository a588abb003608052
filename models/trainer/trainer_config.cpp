#include "models/trainer/trainer_config.h"

namespace ubd::train {

PyramidConfig detector_pyramid(const WindowGeometry& g) {
  PyramidConfig p;
  p.per_octave = 8;
  p.octave_up = 0;
  p.approx = 7;
  p.pad_h = p.pad_w = g.pad();
  p.min_h = p.min_w = g.object;
  return p;
}

bool variant_channels(char variant, ChannelConfig* out) {
  ChannelConfig c;
  c.grad_mag = true;
  c.orient_bins = 6;
  switch (variant) {
    case 'a': c.color = ColorMode::kNone; c.lbp = false; break;
    case 'b': c.color = ColorMode::kLuv; c.lbp = false; break;
    case 'c': c.color = ColorMode::kLuv; c.lbp = true; break;
    case 'd': c.color = ColorMode::kNone; c.lbp = true; break;
    default: return false;
  }
  *out = c;
  return true;
}

}  // namespace ubd::train
