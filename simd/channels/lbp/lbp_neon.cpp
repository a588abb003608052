// NEON rotation-invariant uniform LBP: 4 interior pixels of a row at a time (the border
// columns and the row tail through the scalar span).
//
// The pattern -> code/9 table is the scalar kernel's own (simd/channels/lbp/lbp_patterns.h). Comparisons
// are the scalar's (neighbour >= centre, false for NaN); the result is a table lookup, so the
// output is bit-exact.
#include "simd/lanes/fp_contract_off_neon.h"  // first: see there

#include <arm_neon.h>

#include "simd/channels/table/channel_kernels_neon.h"
#include "simd/lanes/neon_util.h"
#include "simd/channels/lbp/lbp_patterns.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::neon {

void lbp(const float* gray, std::ptrdiff_t src_stride, int width, int height, float* dst,
         std::ptrdiff_t dst_stride) {
  const float* table = lbp_pattern_values();
  for (int y = 0; y < height; ++y) {
    const float* mid = gray + y * src_stride;
    const float* up = y > 0 ? mid - src_stride : mid;
    const float* down = y < height - 1 ? mid + src_stride : mid;
    float* out = dst + y * dst_stride;
    int x = 0;
    if (width >= 6) {
      scalar::lbp_span(gray, src_stride, width, height, y, 0, 1, out);
      // Interior pixels [1, width - 1) in vectors of 4; the last vector is moved back to end
      // at width - 1 (recomputing up to 3 pixels, identically): only the border is scalar.
      const int last = width - 1 - 4;
      for (x = 1; x <= last + 3; x += 4) {
        if (x > last) x = last;
        const float32x4_t c = vld1q_f32(mid + x);
        const float32x4_t nb[8] = {vld1q_f32(mid + x + 1), vld1q_f32(up + x + 1), vld1q_f32(up + x),
                                   vld1q_f32(up + x - 1),  vld1q_f32(mid + x - 1), vld1q_f32(down + x - 1),
                                   vld1q_f32(down + x),    vld1q_f32(down + x + 1)};
        uint32x4_t pattern = vdupq_n_u32(0);
        for (int p = 0; p < 8; ++p)
          pattern = vorrq_u32(pattern, vandq_u32(vcgeq_f32(nb[p], c), vdupq_n_u32(1u << p)));
        vst1q_f32(out + x, lookup4(table, vreinterpretq_s32_u32(pattern)));
      }
      x = width - 1;
    }
    scalar::lbp_span(gray, src_stride, width, height, y, x, width, out);
  }
}

}  // namespace ubd::neon
