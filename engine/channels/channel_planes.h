// A stack of float channel planes living in arena memory (never owned by this struct):
// ChannelPlanes for the code that fills them, ConstChannelPlanes for read-only views (what
// the pyramid hands out: its level planes stay its own between frames).
#pragma once

#include <cstddef>
#include <type_traits>

namespace ubd {

template <typename Float>
struct BasicChannelPlanes {
  Float* data = nullptr;
  int width = 0;  // cells (or pixels, for full-resolution planes)
  int height = 0;
  int channels = 0;
  int row_stride = 0;              // floats from one row to the next (>= width)
  std::size_t channel_stride = 0;  // floats from one channel to the next

  BasicChannelPlanes() = default;
  // Writable planes convert to a read-only view, never the other way.
  template <typename Other, typename = std::enable_if_t<std::is_const_v<Float> && !std::is_const_v<Other>>>
  BasicChannelPlanes(const BasicChannelPlanes<Other>& o)  // NOLINT: implicit on purpose
      : data(o.data), width(o.width), height(o.height), channels(o.channels), row_stride(o.row_stride),
        channel_stride(o.channel_stride) {}

  Float* plane(int k) const { return data + static_cast<std::size_t>(k) * channel_stride; }
  float at(int k, int y, int x) const { return plane(k)[static_cast<std::size_t>(y) * row_stride + x]; }
};

using ChannelPlanes = BasicChannelPlanes<float>;
using ConstChannelPlanes = BasicChannelPlanes<const float>;

}  // namespace ubd
