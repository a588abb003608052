// NEON RGB (or grey) -> grey float, 8 pixels per step; scalar span for the row tail.
// Bit-exact with scalar: the same weights, products summed left to right, no fused
// multiply-add.
#include "simd/lanes/fp_contract_off_neon.h"  // first: see there

#include <arm_neon.h>

#include "simd/channels/table/channel_kernels_neon.h"
#include "simd/channels/color/pixel_bytes_neon.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::neon {

void gray(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height,
          float* dst, std::ptrdiff_t dst_stride) {
  const int bpp = layout.bytes_per_pixel;
  if (bpp < 1 || bpp > 4 || layout.r >= bpp || layout.g >= bpp || layout.b >= bpp) {
    scalar::gray(src, src_stride, layout, width, height, dst, dst_stride);
    return;
  }
  constexpr float kNorm = 1.0f / 255;
  const float32x4_t norm = vdupq_n_f32(kNorm);
  const float32x4_t wr = vdupq_n_f32(0.2989360213f * kNorm), wg = vdupq_n_f32(0.5870430745f * kNorm),
                    wb = vdupq_n_f32(0.1140209043f * kNorm);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = src + y * src_stride;
    float* out = dst + y * dst_stride;
    int x = 0;
    for (; x + 8 <= width; x += 8) {
      const Components8 px = load_8_pixels(row + static_cast<std::ptrdiff_t>(x) * bpp, layout);
      for (int h = 0; h < 2; ++h) {
        const float32x4_t value =
            bpp == 1 ? vmulq_f32(px.r[h], norm)  // grey input: just scaled (the scalar rule)
                     : vaddq_f32(vaddq_f32(vmulq_f32(wr, px.r[h]), vmulq_f32(wg, px.g[h])), vmulq_f32(wb, px.b[h]));
        vst1q_f32(out + x + 4 * h, value);
      }
    }
    scalar::gray_span(row, layout, x, width, out);
  }
}

}  // namespace ubd::neon
