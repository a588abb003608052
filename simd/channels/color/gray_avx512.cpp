// AVX-512 RGB (or grey) -> grey float, 16 pixels at a time; the row tail is one more masked
// vector (masked byte loads and float stores: nothing outside the row is read or written).
// Layouts of more than 4 bytes per pixel go to scalar.
//
// Equal to scalar bit for bit, as the AVX2 kernel: the same pre-scaled weights, the three
// products summed left to right as in the scalar expression (no FMA); grey input is only
// scaled by 1/255. Masked-off tail lanes compute black pixels, whose results are never stored.
#include "simd/lanes/fp_contract_off_avx2.h"  // first: the same rule as the AVX2 files (see there)

#include "simd/channels/table/channel_kernels_avx512.h"
#include "simd/lanes/intrinsics_avx512.h"
#include "simd/channels/color/pixel_bytes_avx512.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::avx512 {
namespace {

constexpr float kNorm = 1.0f / 255;

// One byte per pixel: 16 bytes widened to 16 lanes (a PixelBytes16 load would read 64).
void gray_from_grey(const std::uint8_t* src, std::ptrdiff_t src_stride, int width, int height, float* dst,
                    std::ptrdiff_t dst_stride) {
  const __m512 norm = _mm512_set1_ps(kNorm);
  const int tail = width % 16;
  const __mmask16 tail_lanes = static_cast<__mmask16>((1u << tail) - 1);
  auto scaled = [&](__m128i bytes) { return _mm512_mul_ps(_mm512_cvtepi32_ps(_mm512_cvtepu8_epi32(bytes)), norm); };
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = src + y * src_stride;
    float* out = dst + y * dst_stride;
    int x = 0;
    for (; x + 16 <= width; x += 16)
      _mm512_storeu_ps(out + x, scaled(_mm_loadu_si128(reinterpret_cast<const __m128i*>(row + x))));
    if (tail != 0) _mm512_mask_storeu_ps(out + x, tail_lanes, scaled(_mm_maskz_loadu_epi8(tail_lanes, row + x)));
  }
}

}  // namespace

void gray(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height, float* dst,
          std::ptrdiff_t dst_stride) {
  const int bpp = layout.bytes_per_pixel;
  if (bpp < 1 || bpp > 4 || layout.r >= bpp || layout.g >= bpp || layout.b >= bpp) {
    scalar::gray(src, src_stride, layout, width, height, dst, dst_stride);
    return;
  }
  if (bpp == 1) {
    gray_from_grey(src, src_stride, width, height, dst, dst_stride);
    return;
  }
  const PixelBytes16 pixels(bpp);
  const __m512i mr = pixels.component_mask(layout.r), mg = pixels.component_mask(layout.g),
                mb = pixels.component_mask(layout.b);
  const __m512 wr = _mm512_set1_ps(0.2989360213f * kNorm), wg = _mm512_set1_ps(0.5870430745f * kNorm),
               wb = _mm512_set1_ps(0.1140209043f * kNorm);
  auto grey16 = [&](__m512i px) {
    return _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(wr, component(px, mr)), _mm512_mul_ps(wg, component(px, mg))),
                         _mm512_mul_ps(wb, component(px, mb)));
  };
  const int plain_load_pixels = (64 + bpp - 1) / bpp;  // pixels holding the 64 bytes of a plain load
  const int tail = width % 16;
  const __mmask16 tail_lanes = static_cast<__mmask16>((1u << tail) - 1);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = src + y * src_stride;
    float* out = dst + y * dst_stride;
    int x = 0;
    for (; x + 16 <= width; x += 16) {
      const std::uint8_t* p = row + static_cast<std::ptrdiff_t>(x) * bpp;
      const __m512i px = x + plain_load_pixels <= width ? pixels.load_within(p) : pixels.load_first(p, 16);
      _mm512_storeu_ps(out + x, grey16(px));
    }
    if (tail != 0)
      _mm512_mask_storeu_ps(out + x, tail_lanes,
                            grey16(pixels.load_first(row + static_cast<std::ptrdiff_t>(x) * bpp, tail)));
  }
}

}  // namespace ubd::avx512
