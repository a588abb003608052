// NEON in-place scaling, 4 at a time (one multiply per element, as scalar: exact).
#include "simd/lanes/fp_contract_off_neon.h"  // first: see there

#include <arm_neon.h>

#include "simd/channels/table/channel_kernels_neon.h"

namespace ubd::neon {

void multiply(float* data, std::ptrdiff_t stride, int width, int height, float factor) {
  const float32x4_t f = vdupq_n_f32(factor);
  for (int y = 0; y < height; ++y) {
    float* row = data + y * stride;
    int x = 0;
    for (; x + 4 <= width; x += 4) vst1q_f32(row + x, vmulq_f32(vld1q_f32(row + x), f));
    for (; x < width; ++x) row[x] *= factor;
  }
}

}  // namespace ubd::neon
