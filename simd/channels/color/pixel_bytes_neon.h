// Loading the R, G, B components of 8 interleaved 8-bit pixels (1..4 bytes per pixel) as
// two float32x4 halves each, with the structure loads vld1/vld2/vld3/vld4, which read
// exactly the 8 pixels' bytes (no over-read past the end of the row).
#pragma once

#include <arm_neon.h>

#include <cstdint>

#include "simd/channel_kernels.h"

namespace ubd::neon {

struct Components8 {
  float32x4_t r[2], g[2], b[2];  // pixels 0-3, 4-7
};

inline void widen(uint8x8_t v, float32x4_t out[2]) {
  const uint16x8_t w = vmovl_u8(v);
  out[0] = vcvtq_f32_u32(vmovl_u16(vget_low_u16(w)));
  out[1] = vcvtq_f32_u32(vmovl_u16(vget_high_u16(w)));
}

// bpp in [1, 4]; layout.r/g/b < bpp.
inline Components8 load_8_pixels(const std::uint8_t* p, const PixelLayout& layout) {
  uint8x8_t plane[4];
  switch (layout.bytes_per_pixel) {
    case 1: plane[0] = vld1_u8(p); break;
    case 2: {
      const uint8x8x2_t v = vld2_u8(p);
      plane[0] = v.val[0];
      plane[1] = v.val[1];
      break;
    }
    case 3: {
      const uint8x8x3_t v = vld3_u8(p);
      plane[0] = v.val[0];
      plane[1] = v.val[1];
      plane[2] = v.val[2];
      break;
    }
    default: {
      const uint8x8x4_t v = vld4_u8(p);
      plane[0] = v.val[0];
      plane[1] = v.val[1];
      plane[2] = v.val[2];
      plane[3] = v.val[3];
      break;
    }
  }
  Components8 c;
  widen(plane[layout.r], c.r);
  widen(plane[layout.g], c.g);
  widen(plane[layout.b], c.b);
  return c;
}

// The colour kernels' pixel reader (simd/channels/color/color_vector.h): R, G and B of 8
// pixels as two float vectors each (the structure loads take 8 pixels).
class Pixels {
 public:
  static constexpr int kVectors = 2;  // vectors per component and load
  explicit Pixels(PixelLayout layout) : layout_(layout) {}
  // Pixels [x, x + 8) of the row (inside it).
  void load(const std::uint8_t* row, int x, int /*width*/, float32x4_t r[2], float32x4_t g[2], float32x4_t b[2]) const {
    const Components8 c = load_8_pixels(row + static_cast<std::ptrdiff_t>(x) * layout_.bytes_per_pixel, layout_);
    for (int h = 0; h < 2; ++h) {
      r[h] = c.r[h];
      g[h] = c.g[h];
      b[h] = c.b[h];
    }
  }

 private:
  PixelLayout layout_;
};

}  // namespace ubd::neon
