// Sliding-window scan of one image with the trainer's in-memory model, over the engine's own
// fast feature pyramid (the detector's channel and pyramid settings), for bootstrapping:
// every window that survives the soft cascade, as an object box with its score.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "engine/channels/channel_config.h"
#include "engine/channels/pyramid.h"
#include "engine/core/box.h"
#include "models/trainer/boosted_trees.h"
#include "models/trainer/window_geometry.h"

namespace ubd::train {

class WindowScanner {
 public:
  bool init(const ChannelConfig& channels, const PyramidConfig& pyramid, const WindowGeometry& g, int max_width,
            int max_height, std::string* error);
  // Windows on a stride of one cell at every pyramid level.
  bool scan(const cv::Mat& bgr, const BoostedModel& model, std::vector<Detection>* out, std::string* error);

 private:
  ChannelConfig channels_;
  PyramidConfig pyramid_config_;
  WindowGeometry geometry_;
  std::vector<std::uint8_t> arena_;
  Pyramid pyramid_;
};

// Greedy NMS as the detector does it: by score, a kept box suppresses a lower one when
// intersection / area of the smaller box > overlap.
std::vector<Detection> greedy_nms_min(std::vector<Detection> boxes, float overlap);

}  // namespace ubd::train
