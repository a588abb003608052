// NEON rotation-invariant uniform LBP: 4 interior pixels of a row at a time (the border
// columns and the row tail through the scalar span).
//
// The pattern -> code/9 table is not re-derived here: it is read off the scalar kernel
// itself (one 3 x 3 plane per pattern, built once), so the two can never disagree on the
// definition. Comparisons are the scalar's (neighbour >= centre, false for NaN); the
// result is a table lookup, so the output is bit-exact.
#include "simd/neon/fp_contract_off.h"  // first: see there

#include <arm_neon.h>

#include "simd/neon/channel_kernels_neon.h"
#include "simd/neon/neon_util.h"
#include "simd/scalar/channel_scalar.h"

namespace ubd::neon {
namespace {

struct PatternTable {
  float value[256];
  PatternTable() {
    // Neighbour p of the scalar definition at (dy, dx), counter-clockwise from the east.
    const int dy[8] = {0, -1, -1, -1, 0, 1, 1, 1}, dx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
    for (int pattern = 0; pattern < 256; ++pattern) {
      float plane[9];
      plane[4] = 0.5f;
      for (int p = 0; p < 8; ++p) plane[(1 + dy[p]) * 3 + 1 + dx[p]] = (pattern >> p) & 1 ? 1.0f : 0.0f;
      float out[3];
      scalar::lbp_span(plane, 3, 3, 3, 1, 1, 2, out);
      value[pattern] = out[1];
    }
  }
};

const float* pattern_table() {
  static const PatternTable table;
  return table.value;
}

}  // namespace

void lbp(const float* gray, std::ptrdiff_t src_stride, int width, int height, float* dst,
         std::ptrdiff_t dst_stride) {
  const float* table = pattern_table();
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
