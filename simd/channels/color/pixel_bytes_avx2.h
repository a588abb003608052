// The AVX2 pixel reader: simd/channels/color/pixel_bytes_x86.h with 8 pixels per load, pixels
// 0-3 in the low 128-bit lane and 4-7 in the high one.
#pragma once

#include <immintrin.h>

#include "simd/channels/color/pixel_bytes_x86.h"

namespace ubd::avx2 {
namespace {

struct PixelBytes {
  static __m256i mask(__m128i lane_mask) { return _mm256_broadcastsi128_si256(lane_mask); }
  static __m256i load(const std::uint8_t* p, int bpp) {
    return _mm256_inserti128_si256(_mm256_castsi128_si256(x86_pixels::load_4_pixels(p, bpp)),
                                   x86_pixels::load_4_pixels(p + 4 * bpp, bpp), 1);
  }
  static __m256 component(__m256i pixels, __m256i mask) {
    return _mm256_cvtepi32_ps(_mm256_shuffle_epi8(pixels, mask));
  }
};
using Pixels = x86_pixels::Pixels<PixelBytes>;

}  // namespace
}  // namespace ubd::avx2
