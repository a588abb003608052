// Loading one colour component of 4 interleaved 8-bit pixels as 4 int32 lanes (SSE4.1),
// for any PixelLayout with 1..4 bytes per pixel: the 4 * bpp bytes are loaded exactly (no
// over-read past the end of the row) and one byte shuffle picks component `offset`.
#pragma once

#include <smmintrin.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "simd/channel_kernels.h"

namespace ubd::sse41 {

// Shuffle mask placing byte (i * bpp + offset) into the low byte of int32 lane i.
inline __m128i component_mask(int bpp, int offset) {
  alignas(16) std::uint8_t m[16];
  for (int i = 0; i < 16; ++i) m[i] = i % 4 == 0 ? static_cast<std::uint8_t>(i / 4 * bpp + offset) : 0x80;
  return _mm_load_si128(reinterpret_cast<const __m128i*>(m));
}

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

inline __m128 component(__m128i pixels, __m128i mask) { return _mm_cvtepi32_ps(_mm_shuffle_epi8(pixels, mask)); }

// The colour kernels' pixel reader (simd/channels/color/color_vector.h): R, G and B of 4
// pixels as one float vector each. bpp in [1, 4]; layout.r/g/b < bpp.
class Pixels {
 public:
  static constexpr int kVectors = 1;  // vectors per component and load
  explicit Pixels(PixelLayout layout)
      : bpp_(layout.bytes_per_pixel), r_(component_mask(bpp_, layout.r)), g_(component_mask(bpp_, layout.g)),
        b_(component_mask(bpp_, layout.b)) {}
  // Pixels [x, x + 4) of the row (inside it).
  void load(const std::uint8_t* row, int x, int /*width*/, __m128 r[1], __m128 g[1], __m128 b[1]) const {
    const __m128i px = load_4_pixels(row + static_cast<std::ptrdiff_t>(x) * bpp_, bpp_);
    r[0] = component(px, r_);
    g[0] = component(px, g_);
    b[0] = component(px, b_);
  }

 private:
  int bpp_;
  __m128i r_, g_, b_;
};

}  // namespace ubd::sse41
