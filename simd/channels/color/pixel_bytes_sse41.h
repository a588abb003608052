// The SSE4.1 pixel reader: simd/channels/color/pixel_bytes_x86.h with 4 pixels per load.
#pragma once

#include <smmintrin.h>

#include "simd/channels/color/pixel_bytes_x86.h"

namespace ubd::sse41 {
namespace {

struct PixelBytes {
  static __m128i mask(__m128i lane_mask) { return lane_mask; }
  static __m128i load(const std::uint8_t* p, int bpp) { return x86_pixels::load_4_pixels(p, bpp); }
  static __m128 component(__m128i pixels, __m128i mask) { return _mm_cvtepi32_ps(_mm_shuffle_epi8(pixels, mask)); }
};
using Pixels = x86_pixels::Pixels<PixelBytes>;

}  // namespace
}  // namespace ubd::sse41
