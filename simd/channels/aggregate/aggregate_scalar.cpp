// Block aggregation: multiplier * sum of each shrink x shrink block. Sums go along the row
// first, then down the block's rows (the operation order of imResampleMex's integer-factor
// path, which is what chnsCompute uses for this step).
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/table/channel_scalar.h"

namespace ubd::scalar {

void aggregate(const float* src, std::ptrdiff_t src_stride, int cells_w, int cells_h, int shrink, float multiplier,
               float* dst, std::ptrdiff_t dst_stride) {
  for (int cy = 0; cy < cells_h; ++cy) {
    float* out = dst + cy * dst_stride;
    for (int r = 0; r < shrink; ++r) {
      const float* in = src + (static_cast<std::ptrdiff_t>(cy) * shrink + r) * src_stride;
      for (int cx = 0; cx < cells_w; ++cx) {
        const float* block = in + static_cast<std::ptrdiff_t>(cx) * shrink;
        float row_sum = block[0];
        for (int i = 1; i < shrink; ++i) row_sum += block[i];
        out[cx] = r == 0 ? row_sum : out[cx] + row_sum;
      }
    }
    for (int cx = 0; cx < cells_w; ++cx) out[cx] *= multiplier;
  }
}

}  // namespace ubd::scalar
