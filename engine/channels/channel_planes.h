// A stack of float channel planes living in arena memory (never owned by this struct).
#pragma once

#include <cstddef>

namespace ubd {

struct ChannelPlanes {
  float* data = nullptr;
  int width = 0;    // cells (or pixels, for full-resolution planes)
  int height = 0;
  int channels = 0;
  int row_stride = 0;              // floats from one row to the next (>= width)
  std::size_t channel_stride = 0;  // floats from one channel to the next

  float* plane(int k) { return data + static_cast<std::size_t>(k) * channel_stride; }
  const float* plane(int k) const { return data + static_cast<std::size_t>(k) * channel_stride; }
  float at(int k, int y, int x) const { return plane(k)[static_cast<std::size_t>(y) * row_stride + x]; }
};

}  // namespace ubd
