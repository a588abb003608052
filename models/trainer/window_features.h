// Channel features of one window crop, computed by the engine's own pyramid code (a single
// exact level: the crop is exactly one feature crop), so that the trainer sees the numbers
// the detector will see: same colour conversion, gradients, aggregation and post-smoothing.
//
// Feature index f = (channel * cells_h + row) * cells_w + col over the padded window's
// cells_h x cells_w grid (the crop's discard margin removed).
#pragma once

#include <cstdint>
#include <memory>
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
  int feature_count() const { return channels_.channel_count() * g_.cells_h() * g_.cells_w(); }
  // crop: g.crop_h() x g.crop_w(), 8-bit BGR. Writes feature_count() floats.
  bool compute(const cv::Mat& crop, float* out, std::string* error);
  // The same window as if the frame ended `cut_bottom` cells above the window's bottom and
  // `cut_right` cells left of its right edge: the channels are computed on the crop's part
  // above/left of the cut (a frame ending there, its border gradients and smoothing
  // included), and the window cells beyond the cut get the pyramid's border padding: colour
  // channels replicate the last row/column inside, the other channels are 0
  // (engine/channels/level_padding.h). The cut must leave at least one cell of the window.
  bool compute_cut(const cv::Mat& crop, int cut_bottom, int cut_right, float* out, std::string* error);

 private:
  struct Level {
    int h = 0, w = 0;
    std::vector<std::uint8_t> arena;
    Pyramid pyramid;
  };
  Level* level_for(int h, int w, std::string* error);
  bool run(Level* l, const cv::Mat& crop, std::string* error);

  ChannelConfig channels_;
  PyramidConfig pyramid_config_;
  WindowGeometry g_;
  std::vector<std::unique_ptr<Level>> levels_;  // one per crop size, [0] the full crop
};

// Feature index <-> position in the padded window.
struct FeaturePosition {
  int channel, row, col;
};
inline FeaturePosition feature_position(int f, int cells_h, int cells_w) {
  return FeaturePosition{f / (cells_h * cells_w), (f / cells_w) % cells_h, f % cells_w};
}

}  // namespace ubd::train
