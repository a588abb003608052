// SSE4.1 block sums for shrink = 4 (the engine's), 4 cells at a time with one cell per lane
// (simd/channels/histogram/transpose4_sse41.h); other shrink factors go to scalar.
// Bit-exact with scalar: each block row is summed left to right (((p0 + p1) + p2) + p3),
// the block rows top to bottom, then one multiply.
#include "simd/lanes/fp_contract_off_sse41.h"  // first: see there

#include <smmintrin.h>

#include "simd/channels/table/channel_kernels_sse41.h"
#include "simd/channels/histogram/transpose4_sse41.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::sse41 {

void aggregate(const float* src, std::ptrdiff_t src_stride, int cells_w, int cells_h, int shrink,
               float multiplier, float* dst, std::ptrdiff_t dst_stride) {
  if (shrink != 4) {
    scalar::aggregate(src, src_stride, cells_w, cells_h, shrink, multiplier, dst, dst_stride);
    return;
  }
  const __m128 mult = _mm_set1_ps(multiplier);
  for (int cy = 0; cy < cells_h; ++cy) {
    float* out = dst + cy * dst_stride;
    const float* block_rows = src + static_cast<std::ptrdiff_t>(cy) * 4 * src_stride;
    int cx = 0;
    for (; cx + 4 <= cells_w; cx += 4) {
      __m128 acc = _mm_setzero_ps();
      for (int r = 0; r < 4; ++r) {
        __m128 p[4];
        load_cells_transposed(block_rows + r * src_stride + cx * 4, p);
        const __m128 row_sum = _mm_add_ps(_mm_add_ps(_mm_add_ps(p[0], p[1]), p[2]), p[3]);
        acc = r == 0 ? row_sum : _mm_add_ps(acc, row_sum);
      }
      _mm_storeu_ps(out + cx, _mm_mul_ps(acc, mult));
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

}  // namespace ubd::sse41
