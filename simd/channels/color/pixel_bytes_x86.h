// The SSE4.1 and AVX2 colour kernels' pixel reader (simd/channels/color/color_vector.h), for any
// PixelLayout with 1..4 bytes per pixel: the bytes of 4 pixels are loaded exactly (no over-read
// past the end of the row) into each 128-bit lane, and one in-lane byte shuffle (the same mask
// in every lane) picks component `offset` of each pixel into an int32 lane.
//
// Internal linkage: the SSE4.1 and AVX2 files each compile their own copy with their own flags.
#pragma once

#include <smmintrin.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "simd/channel_kernels.h"

namespace ubd::x86_pixels {
namespace {

// Shuffle mask placing byte (i * bpp + offset) of a 128-bit lane into the low byte of int32 lane i.
inline __m128i component_mask(int bpp, int offset) {
  alignas(16) std::uint8_t m[16];
  for (int i = 0; i < 16; ++i) m[i] = i % 4 == 0 ? static_cast<std::uint8_t>(i / 4 * bpp + offset) : 0x80;
  return _mm_load_si128(reinterpret_cast<const __m128i*>(m));
}

// The 4 * bpp bytes of 4 pixels in the low bytes of a 128-bit register.
inline __m128i load_4_pixels(const std::uint8_t* p, int bpp) {
  switch (bpp) {
    case 1: {
      std::int32_t a;
      std::memcpy(&a, p, 4);
      return _mm_cvtsi32_si128(a);
    }
    case 2: return _mm_loadl_epi64(reinterpret_cast<const __m128i*>(p));
    case 3: {
      std::int32_t c;
      std::memcpy(&c, p + 8, 4);
      return _mm_insert_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p)), c, 2);
    }
    default: return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
  }
}

// R, G and B of the pixels of one load as one float vector each. B gives the ISA's forms of
// mask(component_mask) (the mask in every 128-bit lane), load(p, bpp) (the pixels' bytes,
// 4 pixels per 128-bit lane) and component(bytes, mask) (the picked bytes as floats).
// bpp in [1, 4]; layout.r/g/b < bpp.
template <class B>
class Pixels {
 public:
  using Bytes = decltype(B::load(nullptr, 0));
  using V = decltype(B::component(Bytes{}, Bytes{}));
  static constexpr int kVectors = 1;  // vectors per component and load
  explicit Pixels(PixelLayout layout)
      : bpp_(layout.bytes_per_pixel), r_(B::mask(component_mask(bpp_, layout.r))),
        g_(B::mask(component_mask(bpp_, layout.g))), b_(B::mask(component_mask(bpp_, layout.b))) {}
  // The pixels from x of one load (4 per 128-bit lane) of the row (inside it).
  void load(const std::uint8_t* row, int x, int /*width*/, V r[1], V g[1], V b[1]) const {
    const Bytes px = B::load(row + static_cast<std::ptrdiff_t>(x) * bpp_, bpp_);
    r[0] = B::component(px, r_);
    g[0] = B::component(px, g_);
    b[0] = B::component(px, b_);
  }

 private:
  int bpp_;
  Bytes r_, g_, b_;
};

}  // namespace
}  // namespace ubd::x86_pixels
