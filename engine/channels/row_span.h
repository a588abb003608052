// Rows [begin, end) of a frame: how the strip schedule (channel_strip.cpp) names the rows each
// stage reads and makes.
#pragma once

#include <algorithm>

namespace ubd {

struct RowSpan {
  int begin = 0, end = 0;
  int rows() const { return end - begin; }
  bool empty() const { return end <= begin; }
  // `halo` more rows each side, clipped to the frame's rows [0, height).
  RowSpan widened(int halo, int height) const {
    return RowSpan{begin - halo > 0 ? begin - halo : 0, end + halo < height ? end + halo : height};
  }
};

// The smallest span holding both (an empty span adds nothing).
inline RowSpan cover(const RowSpan& a, const RowSpan& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return RowSpan{std::min(a.begin, b.begin), std::max(a.end, b.end)};
}

}  // namespace ubd
