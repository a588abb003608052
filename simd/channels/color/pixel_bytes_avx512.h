// Loading one colour component of 16 interleaved 8-bit pixels as 16 int32 lanes (AVX-512),
// for any PixelLayout with 1..4 bytes per pixel. A plain 64-byte load where the row has
// that many bytes left, else a masked byte load of exactly the pixels' bytes (no over-read
// past the end of the row, and no fault for a short tail);
// one dword permute then gives each 128-bit lane the bytes of 4 pixels, so that one
// in-lane byte shuffle (the same mask in every lane, as in simd/channels/color/pixel_bytes_avx2.h) picks
// component `offset` of each pixel.
#pragma once

#include <cstdint>

#include "simd/lanes/intrinsics_avx512.h"

namespace ubd::avx512 {
namespace {

class PixelBytes16 {
 public:
  explicit PixelBytes16(int bpp) : bpp_(bpp) {
    // Dword j of 128-bit lane i <- dword i * bpp + j of the loaded bytes (j < bpp; the
    // other dwords are never picked by the byte shuffle).
    alignas(64) std::int32_t d[16];
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) d[4 * i + j] = i * bpp + (j < bpp ? j : 0);
    spread_ = _mm512_load_si512(d);
  }

  // Shuffle mask placing byte (p * bpp + offset) of a 128-bit lane into the low byte of its
  // int32 lane p.
  __m512i component_mask(int offset) const {
    alignas(64) std::uint8_t m[64];
    for (int lane = 0; lane < 4; ++lane)
      for (int i = 0; i < 16; ++i)
        m[lane * 16 + i] = i % 4 == 0 ? static_cast<std::uint8_t>(i / 4 * bpp_ + offset) : 0x80;
    return _mm512_load_si512(m);
  }

  // The 16 pixels at p, through a plain 64-byte load (also reading the next pixels of the
  // row when bpp < 4): only where at least 64 bytes of the row start at p.
  __m512i load_within(const std::uint8_t* p) const {
    return _mm512_permutexvar_epi32(spread_, _mm512_loadu_si512(p));
  }

  // The first n (1..16) pixels at p; the bytes of the others are zero.
  __m512i load_first(const std::uint8_t* p, int n) const {
    const int bytes = n * bpp_;
    const __mmask64 mask = bytes >= 64 ? ~__mmask64{0} : (__mmask64{1} << bytes) - 1;
    return _mm512_permutexvar_epi32(spread_, _mm512_maskz_loadu_epi8(mask, p));
  }

 private:
  int bpp_;
  __m512i spread_;
};

inline __m512 component(__m512i pixels, __m512i mask) {
  return _mm512_cvtepi32_ps(_mm512_shuffle_epi8(pixels, mask));
}

}  // namespace
}  // namespace ubd::avx512
