// The largest frame an init() sized its buffers for: what compute() then admits.
#pragma once

namespace ubd {

struct FrameBound {
  int max_width = 0;
  int max_height = 0;
  bool admits(int width, int height) const { return width <= max_width && height <= max_height; }
};

}  // namespace ubd
