// NEON block sums for shrink = 4 (the engine's), 4 cells at a time with one cell per lane
// (vld4q_f32 de-interleaves "pixel j of 4 cells"); other shrink factors go to scalar.
// Bit-exact with scalar: each block row is summed left to right (((p0 + p1) + p2) + p3),
// the block rows top to bottom, then one multiply.
#include "simd/lanes/fp_contract_off_neon.h"  // first: see there

#include <arm_neon.h>

#include "simd/channels/table/channel_kernels_neon.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::neon {

void aggregate(const float* src, std::ptrdiff_t src_stride, int cells_w, int cells_h, int shrink,
               float multiplier, float* dst, std::ptrdiff_t dst_stride) {
  if (shrink != 4) {
    scalar::aggregate(src, src_stride, cells_w, cells_h, shrink, multiplier, dst, dst_stride);
    return;
  }
  const float32x4_t mult = vdupq_n_f32(multiplier);
  for (int cy = 0; cy < cells_h; ++cy) {
    float* out = dst + cy * dst_stride;
    const float* block_rows = src + static_cast<std::ptrdiff_t>(cy) * 4 * src_stride;
    int cx = 0;
    for (; cx + 4 <= cells_w; cx += 4) {
      float32x4_t acc = vdupq_n_f32(0);
      for (int r = 0; r < 4; ++r) {
        const float32x4x4_t p = vld4q_f32(block_rows + r * src_stride + cx * 4);
        const float32x4_t row_sum = vaddq_f32(vaddq_f32(vaddq_f32(p.val[0], p.val[1]), p.val[2]), p.val[3]);
        acc = r == 0 ? row_sum : vaddq_f32(acc, row_sum);
      }
      vst1q_f32(out + cx, vmulq_f32(acc, mult));
    }
    for (; cx < cells_w; ++cx) {
      float sum = 0;
      for (int r = 0; r < 4; ++r) {
        const float* b = block_rows + r * src_stride + cx * 4;
        const float row_sum = b[0] + b[1] + b[2] + b[3];
        sum = r == 0 ? row_sum : sum + row_sum;
      }
      out[cx] = sum * multiplier;
    }
  }
}

}  // namespace ubd::neon
