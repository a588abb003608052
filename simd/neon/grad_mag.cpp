// NEON gradient magnitude and orientation: 4 interior pixels of a row at a time; the
// border columns (one-sided differences) and the row tail go through the scalar span, so
// the definition lives in one place (simd/scalar/grad_mag.cpp).
//
// Equal to scalar bit for bit: the same differences, the same products and sums in the
// same order (no fused multiply-add), "strictly greater" selection with the first plane
// winning ties, rsqrt/rcp from the reference tables (channel_approx.h), the same clamp,
// truncating conversion of the acos index, and a sign flip (exact, like the scalar
// negation) when Gy is negative.
#include "simd/neon/fp_contract_off.h"  // first: see there

#include <arm_neon.h>

#include "simd/neon/channel_approx.h"
#include "simd/neon/channel_kernels_neon.h"
#include "simd/scalar/channel_scalar.h"

namespace ubd::neon {

void grad_mag(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height,
              float* mag, float* ori, std::ptrdiff_t dst_stride) {
  const std::uint32_t* rcp_table = rcp_mantissa_table();
  const std::uint32_t* rsqrt_table = rsqrt_mantissa_table();
  const float* acos_table = grad_acos_table();
  const float32x4_t half = vdupq_n_f32(0.5f);
  const float32x4_t max_inv = vdupq_n_f32(1e10f);
  const float32x4_t steps = vdupq_n_f32(static_cast<float>(kAcosTableSteps));
  const uint32x4_t sign_mask = vdupq_n_u32(0x80000000u);
  // Index clamp: unreachable for finite inputs; keeps a NaN input from reading outside the table.
  const int32x4_t lo_index = vdupq_n_s32(-kAcosTableSpan), hi_index = vdupq_n_s32(kAcosTableSpan - 1);
  for (int y = 0; y < height; ++y) {
    float* mag_row = mag + y * dst_stride;
    float* ori_row = ori != nullptr ? ori + y * dst_stride : nullptr;
    const std::ptrdiff_t row = y * src_stride;
    const std::ptrdiff_t up = y > 0 ? -src_stride : 0;
    const std::ptrdiff_t down = y < height - 1 ? src_stride : 0;
    const float32x4_t gy_scale = vdupq_n_f32(height == 1 ? 0.0f : (y > 0 && y < height - 1) ? 0.5f : 1.0f);
    int x = 0;
    if (width >= 6) {
      scalar::grad_mag_span(planes, plane_count, src_stride, width, height, y, 0, 1, mag_row, ori_row);
      // Interior pixels [1, width - 1) in vectors of 4; the last vector is moved back to end
      // at width - 1 (recomputing up to 3 pixels, identically): only the border is scalar.
      const int last = width - 1 - 4;
      for (x = 1; x <= last + 3; x += 4) {
        if (x > last) x = last;
        float32x4_t best_gx = vdupq_n_f32(0), best_gy = best_gx, best_m2 = best_gx;
        for (int c = 0; c < plane_count; ++c) {
          const float* p = planes[c] + row + x;
          const float32x4_t gx = vmulq_f32(vsubq_f32(vld1q_f32(p + 1), vld1q_f32(p - 1)), half);
          const float32x4_t gy = vmulq_f32(vsubq_f32(vld1q_f32(p + down), vld1q_f32(p + up)), gy_scale);
          const float32x4_t m2 = vaddq_f32(vmulq_f32(gx, gx), vmulq_f32(gy, gy));
          if (c == 0) {
            best_gx = gx;
            best_gy = gy;
            best_m2 = m2;
          } else {
            const uint32x4_t wins = vcgtq_f32(m2, best_m2);
            best_gx = vbslq_f32(wins, gx, best_gx);
            best_gy = vbslq_f32(wins, gy, best_gy);
            best_m2 = vbslq_f32(wins, m2, best_m2);
          }
        }
        float32x4_t inv = reference_rsqrt4(best_m2, rsqrt_table);
        // !(inv < 1e10) -> 1e10, as scalar (a NaN compares false and is replaced too).
        inv = vbslq_f32(vcltq_f32(inv, max_inv), inv, max_inv);
        vst1q_f32(mag_row + x, reference_rcp4(inv, rcp_table));
        if (ori_row != nullptr) {
          const float32x4_t c = vmulq_f32(vmulq_f32(best_gx, inv), steps);
          const float32x4_t flipped = vreinterpretq_f32_u32(
              veorq_u32(vreinterpretq_u32_f32(c), vandq_u32(vreinterpretq_u32_f32(best_gy), sign_mask)));
          int32x4_t index = vcvtq_s32_f32(flipped);  // truncation, as (int) in scalar
          index = vminq_s32(vmaxq_s32(index, lo_index), hi_index);
          vst1q_f32(ori_row + x, lookup4(acos_table, index));
        }
      }
      x = width - 1;
    }
    scalar::grad_mag_span(planes, plane_count, src_stride, width, height, y, x, width, mag_row, ori_row);
  }
}

}  // namespace ubd::neon
