// SSE4.1 gradient magnitude and orientation: 4 interior pixels of a row at a time; the
// border columns (one-sided differences) and the row tail go through the scalar span, so
// the definition lives in one place (simd/scalar/grad_mag.cpp).
//
// Equal to scalar bit for bit: the same differences, the same products and sums in the
// same order (no FMA), "strictly greater" selection with the first plane winning ties,
// rsqrt/rcp equal to the reference tables (channel_approx.h), the same clamp, truncating
// conversion of the acos index, and a sign flip (exact, like the scalar negation) when Gy
// is negative.
#include "simd/sse41/fp_contract_off.h"  // first: see there

#include <smmintrin.h>

#include "simd/sse41/channel_approx.h"
#include "simd/sse41/channel_kernels_sse41.h"
#include "simd/scalar/channel_scalar.h"

namespace ubd::sse41 {

void grad_mag(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height,
              float* mag, float* ori, std::ptrdiff_t dst_stride) {
  const Approx approx = approx_state();
  const float* acos_table = grad_acos_table();
  const __m128 half = _mm_set1_ps(0.5f);
  const __m128 max_inv = _mm_set1_ps(1e10f);
  const __m128 steps = _mm_set1_ps(static_cast<float>(kAcosTableSteps));
  const __m128 sign_mask = _mm_castsi128_ps(_mm_set1_epi32(static_cast<int>(0x80000000u)));
  // Index clamp: unreachable for finite inputs; keeps a NaN input from reading outside the table.
  const __m128i lo_index = _mm_set1_epi32(-kAcosTableSpan), hi_index = _mm_set1_epi32(kAcosTableSpan - 1);
  for (int y = 0; y < height; ++y) {
    float* mag_row = mag + y * dst_stride;
    float* ori_row = ori != nullptr ? ori + y * dst_stride : nullptr;
    const std::ptrdiff_t row = y * src_stride;
    const std::ptrdiff_t up = y > 0 ? -src_stride : 0;
    const std::ptrdiff_t down = y < height - 1 ? src_stride : 0;
    const __m128 gy_scale = _mm_set1_ps(height == 1 ? 0.0f : (y > 0 && y < height - 1) ? 0.5f : 1.0f);
    int x = 0;
    if (width >= 6) {
      scalar::grad_mag_span(planes, plane_count, src_stride, width, height, y, 0, 1, mag_row, ori_row);
      // Interior pixels [1, width - 1) in vectors of 4; the last vector is moved back to end
      // at width - 1 (recomputing up to 3 pixels, identically): only the border is scalar.
      const int last = width - 1 - 4;
      for (x = 1; x <= last + 3; x += 4) {
        if (x > last) x = last;
        __m128 best_gx = _mm_setzero_ps(), best_gy = best_gx, best_m2 = best_gx;
        for (int c = 0; c < plane_count; ++c) {
          const float* p = planes[c] + row + x;
          const __m128 gx = _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(p + 1), _mm_loadu_ps(p - 1)), half);
          const __m128 gy = _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(p + down), _mm_loadu_ps(p + up)), gy_scale);
          const __m128 m2 = _mm_add_ps(_mm_mul_ps(gx, gx), _mm_mul_ps(gy, gy));
          if (c == 0) {
            best_gx = gx;
            best_gy = gy;
            best_m2 = m2;
          } else {
            const __m128 wins = _mm_cmpgt_ps(m2, best_m2);
            best_gx = _mm_blendv_ps(best_gx, gx, wins);
            best_gy = _mm_blendv_ps(best_gy, gy, wins);
            best_m2 = _mm_blendv_ps(best_m2, m2, wins);
          }
        }
        __m128 inv = reference_rsqrt4(best_m2, approx);
        // !(inv < 1e10) -> 1e10, as scalar (a NaN compares false and is replaced too).
        inv = _mm_blendv_ps(max_inv, inv, _mm_cmplt_ps(inv, max_inv));
        _mm_storeu_ps(mag_row + x, reference_rcp4(inv, approx));
        if (ori_row != nullptr) {
          __m128 c = _mm_mul_ps(_mm_mul_ps(best_gx, inv), steps);
          c = _mm_xor_ps(c, _mm_and_ps(best_gy, sign_mask));
          __m128i index = _mm_cvttps_epi32(c);
          index = _mm_min_epi32(_mm_max_epi32(index, lo_index), hi_index);
          _mm_storeu_ps(ori_row + x, lookup4(acos_table, index));
        }
      }
      x = width - 1;
    }
    scalar::grad_mag_span(planes, plane_count, src_stride, width, height, y, x, width, mag_row, ori_row);
  }
}

}  // namespace ubd::sse41
