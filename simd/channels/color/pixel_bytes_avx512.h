// Loading one colour component of 16 interleaved 8-bit pixels as 16 int32 lanes (AVX-512),
// for any PixelLayout with 1..4 bytes per pixel. A plain 64-byte load where the row has
// that many bytes left, else a masked byte load of exactly the pixels' bytes (no over-read
// past the end of the row, and no fault for a short tail);
// one dword permute then gives each 128-bit lane the bytes of 4 pixels, so that one
// in-lane byte shuffle (the same mask in every lane, as in simd/channels/color/pixel_bytes_avx2.h) picks
// component `offset` of each pixel.
#pragma once

#include <cstddef>
#include <cstdint>

#include "simd/lanes/intrinsics_avx512.h"
#include "simd/channel_kernels.h"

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
  __m512i load_within(const std::uint8_t* p) const { return _mm512_permutexvar_epi32(spread_, _mm512_loadu_si512(p)); }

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

inline __m512 component(__m512i pixels, __m512i mask) { return _mm512_cvtepi32_ps(_mm512_shuffle_epi8(pixels, mask)); }

// The colour kernels' pixel reader (simd/channels/color/color_vector.h): R, G and B of 16
// pixels as one float vector each, and of the row's last 1..15 (load_first). Grey input
// (1 byte per pixel) widens 16 bytes instead (a PixelBytes16 load would read 64).
class Pixels {
 public:
  static constexpr int kVectors = 1;  // vectors per component and load
  explicit Pixels(PixelLayout layout)
      : bpp_(layout.bytes_per_pixel), plain_load_pixels_((64 + bpp_ - 1) / bpp_), bytes_(bpp_),
        r_(bytes_.component_mask(layout.r)), g_(bytes_.component_mask(layout.g)), b_(bytes_.component_mask(layout.b)) {}
  // Pixels [x, x + 16) of a row of `width` pixels (inside it).
  void load(const std::uint8_t* row, int x, int width, __m512 r[1], __m512 g[1], __m512 b[1]) const {
    if (bpp_ == 1) {
      r[0] = g[0] = b[0] = widen(_mm_loadu_si128(reinterpret_cast<const __m128i*>(row + x)));
      return;
    }
    const std::uint8_t* p = row + static_cast<std::ptrdiff_t>(x) * bpp_;
    // A masked load measured slower than a plain one (48 bytes crossing cache lines).
    split(x + plain_load_pixels_ <= width ? bytes_.load_within(p) : bytes_.load_first(p, 16), r, g, b);
  }
  // Pixels [x, x + n) of the row, n in [1, 16); the other lanes hold black pixels.
  void load_first(const std::uint8_t* row, int x, int n, __m512 r[1], __m512 g[1], __m512 b[1]) const {
    if (bpp_ == 1) {
      r[0] = g[0] = b[0] = widen(_mm_maskz_loadu_epi8(static_cast<__mmask16>((1u << n) - 1), row + x));
      return;
    }
    split(bytes_.load_first(row + static_cast<std::ptrdiff_t>(x) * bpp_, n), r, g, b);
  }

 private:
  static __m512 widen(__m128i bytes) { return _mm512_cvtepi32_ps(_mm512_cvtepu8_epi32(bytes)); }
  void split(__m512i px, __m512 r[1], __m512 g[1], __m512 b[1]) const {
    r[0] = component(px, r_);
    g[0] = component(px, g_);
    b[0] = component(px, b_);
  }

  int bpp_;
  int plain_load_pixels_;  // pixels holding the 64 bytes of a plain load
  PixelBytes16 bytes_;
  __m512i r_, g_, b_;
};

}  // namespace
}  // namespace ubd::avx512
