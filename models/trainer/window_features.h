// Channel features of one window crop, computed by the engine's own pyramid code (a single
// exact level: the crop is exactly one feature crop), so that the trainer sees the numbers
// the detector will see: same colour conversion, gradients, aggregation and post-smoothing.
//
// Feature index f = (channel * cells + row) * cells + col over the padded window's
// cells x cells grid (the crop's discard margin removed).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "engine/channels/channel_config.h"
#include "engine/channels/pyramid.h"
#include "models/trainer/window_geometry.h"

namespace ubd::train {

class WindowFeatures {
 public:
  bool init(const ChannelConfig& channels, const PyramidConfig& pyramid, const WindowGeometry& g, std::string* error);
  int feature_count() const { return channels_.channel_count() * cells_ * cells_; }
  // crop: g.crop() x g.crop(), 8-bit BGR. Writes feature_count() floats.
  bool compute(const cv::Mat& crop, float* out, std::string* error);

 private:
  ChannelConfig channels_;
  WindowGeometry geometry_;
  int cells_ = 0;
  std::vector<std::uint8_t> arena_;
  Pyramid pyramid_;
};

// Feature index <-> position in the padded window.
struct FeaturePosition {
  int channel, row, col;
};
inline FeaturePosition feature_position(int f, int cells) {
  return FeaturePosition{f / (cells * cells), (f / cells) % cells, f % cells};
}

}  // namespace ubd::train
