// Loading one colour component of 8 interleaved 8-bit pixels as 8 int32 lanes (AVX2), for
// any PixelLayout with 1..4 bytes per pixel. Pixels 0-3 go to the low 128-bit lane and
// 4-7 to the high one, so one in-lane byte shuffle (the same mask in both lanes) picks
// component `offset` of each pixel. Loads read exactly the 8 pixels' bytes (no over-read
// past the end of the row).
#pragma once

#include <immintrin.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "simd/channel_kernels.h"

namespace ubd::avx2 {

// Shuffle mask placing byte (i * bpp + offset) of a lane into the low byte of int32 lane i.
inline __m256i component_mask(int bpp, int offset) {
  alignas(32) std::uint8_t m[32];
  for (int half = 0; half < 2; ++half)
    for (int i = 0; i < 16; ++i) m[half * 16 + i] = i % 4 == 0 ? static_cast<std::uint8_t>(i / 4 * bpp + offset) : 0x80;
  return _mm256_load_si256(reinterpret_cast<const __m256i*>(m));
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

inline __m256i load_8_pixels(const std::uint8_t* p, int bpp) {
  return _mm256_inserti128_si256(_mm256_castsi128_si256(load_4_pixels(p, bpp)), load_4_pixels(p + 4 * bpp, bpp), 1);
}

inline __m256 component(__m256i pixels, __m256i mask) { return _mm256_cvtepi32_ps(_mm256_shuffle_epi8(pixels, mask)); }

// The colour kernels' pixel reader (simd/channels/color/color_vector.h): R, G and B of 8
// pixels as one float vector each. bpp in [1, 4]; layout.r/g/b < bpp.
class Pixels {
 public:
  static constexpr int kVectors = 1;  // vectors per component and load
  explicit Pixels(PixelLayout layout)
      : bpp_(layout.bytes_per_pixel), r_(component_mask(bpp_, layout.r)), g_(component_mask(bpp_, layout.g)),
        b_(component_mask(bpp_, layout.b)) {}
  // Pixels [x, x + 8) of the row (inside it).
  void load(const std::uint8_t* row, int x, int /*width*/, __m256 r[1], __m256 g[1], __m256 b[1]) const {
    const __m256i px = load_8_pixels(row + static_cast<std::ptrdiff_t>(x) * bpp_, bpp_);
    r[0] = component(px, r_);
    g[0] = component(px, g_);
    b[0] = component(px, b_);
  }

 private:
  int bpp_;
  __m256i r_, g_, b_;
};

}  // namespace ubd::avx2
