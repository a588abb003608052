#include "engine/channels/level_padding.h"

#include <cstring>

namespace ubd {

void pad_plane(float* plane, std::ptrdiff_t row_stride, int inner_h, int inner_w, int pad_h, int pad_w,
               bool replicate) {
  const int full_w = inner_w + 2 * pad_w;
  const std::size_t row_bytes = static_cast<std::size_t>(full_w) * sizeof(float);
  // Left and right borders of the interior rows.
  for (int y = pad_h; y < pad_h + inner_h; ++y) {
    float* row = plane + y * row_stride;
    const float left = replicate ? row[pad_w] : 0.0f;
    const float right = replicate ? row[pad_w + inner_w - 1] : 0.0f;
    for (int x = 0; x < pad_w; ++x) {
      row[x] = left;
      row[pad_w + inner_w + x] = right;
    }
  }
  // Top and bottom rows: copies of the first / last padded interior row, or zeros.
  const float* first = plane + pad_h * row_stride;
  const float* last = plane + (pad_h + inner_h - 1) * row_stride;
  for (int y = 0; y < pad_h; ++y) {
    float* top = plane + y * row_stride;
    float* bottom = plane + (pad_h + inner_h + y) * row_stride;
    if (replicate) {
      std::memcpy(top, first, row_bytes);
      std::memcpy(bottom, last, row_bytes);
    } else {
      std::memset(top, 0, row_bytes);
      std::memset(bottom, 0, row_bytes);
    }
  }
}

}  // namespace ubd
