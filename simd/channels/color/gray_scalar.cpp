// RGB (any byte order) or grey -> grey float in [0,1], the toolbox's rgbConvert 'gray'
// weights (those of rgb2gray). Used by the grey channel (pose models) and the LBP channel.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/table/channel_scalar.h"

namespace ubd::scalar {

void gray_span(const std::uint8_t* row, PixelLayout layout, int x_begin, int x_end, float* dst) {
  constexpr float kNorm = 1.0f / 255;
  const int bpp = layout.bytes_per_pixel;
  if (bpp == 1) {
    for (int x = x_begin; x < x_end; ++x) dst[x] = row[x] * kNorm;
    return;
  }
  const float wr = 0.2989360213f * kNorm, wg = 0.5870430745f * kNorm, wb = 0.1140209043f * kNorm;
  for (int x = x_begin; x < x_end; ++x) {
    const std::uint8_t* p = row + static_cast<std::ptrdiff_t>(x) * bpp;
    dst[x] = wr * p[layout.r] + wg * p[layout.g] + wb * p[layout.b];
  }
}

void gray(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height, float* dst,
          std::ptrdiff_t dst_stride) {
  for (int y = 0; y < height; ++y) gray_span(src + y * src_stride, layout, 0, width, dst + y * dst_stride);
}

}  // namespace ubd::scalar
