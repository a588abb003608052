// AVX2 RGB (or grey) -> grey float, 8 pixels at a time; scalar span for the row tail.
// Bit-exact with scalar: the same weights, products summed left to right, no FMA.
#include "simd/lanes/fp_contract_off_avx2.h"  // first: see there

#include <immintrin.h>

#include "simd/channels/table/channel_kernels_avx2.h"
#include "simd/channels/color/pixel_bytes_avx2.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::avx2 {

void gray(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height,
          float* dst, std::ptrdiff_t dst_stride) {
  const int bpp = layout.bytes_per_pixel;
  if (bpp < 1 || bpp > 4 || layout.r >= bpp || layout.g >= bpp || layout.b >= bpp) {
    scalar::gray(src, src_stride, layout, width, height, dst, dst_stride);
    return;
  }
  constexpr float kNorm = 1.0f / 255;
  const __m256 norm = _mm256_set1_ps(kNorm);
  const __m256 wr = _mm256_set1_ps(0.2989360213f * kNorm), wg = _mm256_set1_ps(0.5870430745f * kNorm),
               wb = _mm256_set1_ps(0.1140209043f * kNorm);
  const __m256i mr = component_mask(bpp, layout.r), mg = component_mask(bpp, layout.g),
                mb = component_mask(bpp, layout.b);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = src + y * src_stride;
    float* out = dst + y * dst_stride;
    int x = 0;
    for (; x + 8 <= width; x += 8) {
      const __m256i px = load_8_pixels(row + static_cast<std::ptrdiff_t>(x) * bpp, bpp);
      __m256 value;
      if (bpp == 1) {  // grey input: just scaled (the scalar rule for 1 byte per pixel)
        value = _mm256_mul_ps(component(px, mr), norm);
      } else {
        value = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(wr, component(px, mr)), _mm256_mul_ps(wg, component(px, mg))),
                              _mm256_mul_ps(wb, component(px, mb)));
      }
      _mm256_storeu_ps(out + x, value);
    }
    scalar::gray_span(row, layout, x, width, out);
  }
}

}  // namespace ubd::avx2
