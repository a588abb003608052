// AVX2 gradient magnitude and orientation: 8 interior pixels of a row at a time; the
// border columns (one-sided differences) and the row tail go through the scalar span, so
// the definition lives in one place (simd/scalar/grad_mag.cpp).
//
// Equal to scalar bit for bit: the same differences, the same products and sums in the
// same order (no FMA), "strictly greater" selection with the first plane winning ties,
// rsqrt/rcp equal to the reference tables (channel_approx.h), the same clamp, truncating
// conversion of the acos index, and a sign flip (exact, like the scalar negation) when Gy
// is negative.
#include "simd/avx2/fp_contract_off.h"  // first: see there

#include <immintrin.h>

#include "simd/avx2/channel_approx.h"
#include "simd/avx2/channel_kernels_avx2.h"
#include "simd/scalar/channel_scalar.h"

namespace ubd::avx2 {

void grad_mag(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height,
              float* mag, float* ori, std::ptrdiff_t dst_stride) {
  const Approx approx = approx_state();
  const float* acos_table = grad_acos_table();
  const __m256 half = _mm256_set1_ps(0.5f);
  const __m256 max_inv = _mm256_set1_ps(1e10f);
  const __m256 steps = _mm256_set1_ps(static_cast<float>(kAcosTableSteps));
  const __m256 sign_mask = _mm256_castsi256_ps(_mm256_set1_epi32(static_cast<int>(0x80000000u)));
  // Index clamp: unreachable for finite inputs; keeps a NaN input from reading outside the table.
  const __m256i lo_index = _mm256_set1_epi32(-kAcosTableSpan), hi_index = _mm256_set1_epi32(kAcosTableSpan - 1);
  for (int y = 0; y < height; ++y) {
    float* mag_row = mag + y * dst_stride;
    float* ori_row = ori != nullptr ? ori + y * dst_stride : nullptr;
    const std::ptrdiff_t row = y * src_stride;
    const std::ptrdiff_t up = y > 0 ? -src_stride : 0;
    const std::ptrdiff_t down = y < height - 1 ? src_stride : 0;
    const __m256 gy_scale = _mm256_set1_ps(height == 1 ? 0.0f : (y > 0 && y < height - 1) ? 0.5f : 1.0f);
    int x = 0;
    if (width >= 10) {
      scalar::grad_mag_span(planes, plane_count, src_stride, width, height, y, 0, 1, mag_row, ori_row);
      // Interior pixels [1, width - 1) in vectors of 8; the last vector is moved back to end
      // at width - 1 (it recomputes up to 7 pixels, with the same result), so only the
      // border pixel is left to the scalar span.
      const int last = width - 1 - 8;
      for (x = 1; x <= last + 7; x += 8) {
        if (x > last) x = last;
        __m256 best_gx = _mm256_setzero_ps(), best_gy = best_gx, best_m2 = best_gx;
        for (int c = 0; c < plane_count; ++c) {
          const float* p = planes[c] + row + x;
          const __m256 gx = _mm256_mul_ps(_mm256_sub_ps(_mm256_loadu_ps(p + 1), _mm256_loadu_ps(p - 1)), half);
          const __m256 gy = _mm256_mul_ps(_mm256_sub_ps(_mm256_loadu_ps(p + down), _mm256_loadu_ps(p + up)), gy_scale);
          const __m256 m2 = _mm256_add_ps(_mm256_mul_ps(gx, gx), _mm256_mul_ps(gy, gy));
          if (c == 0) {
            best_gx = gx;
            best_gy = gy;
            best_m2 = m2;
          } else {
            const __m256 wins = _mm256_cmp_ps(m2, best_m2, _CMP_GT_OQ);
            best_gx = _mm256_blendv_ps(best_gx, gx, wins);
            best_gy = _mm256_blendv_ps(best_gy, gy, wins);
            best_m2 = _mm256_blendv_ps(best_m2, m2, wins);
          }
        }
        __m256 inv = reference_rsqrt8(best_m2, approx);
        // !(inv < 1e10) -> 1e10, as scalar (a NaN compares false and is replaced too).
        inv = _mm256_blendv_ps(max_inv, inv, _mm256_cmp_ps(inv, max_inv, _CMP_LT_OQ));
        _mm256_storeu_ps(mag_row + x, reference_rcp8(inv, approx));
        if (ori_row != nullptr) {
          __m256 c = _mm256_mul_ps(_mm256_mul_ps(best_gx, inv), steps);
          c = _mm256_xor_ps(c, _mm256_and_ps(best_gy, sign_mask));
          __m256i index = _mm256_cvttps_epi32(c);
          index = _mm256_min_epi32(_mm256_max_epi32(index, lo_index), hi_index);
          _mm256_storeu_ps(ori_row + x, _mm256_i32gather_ps(acos_table, index, 4));
        }
      }
      x = width - 1;
    }
    scalar::grad_mag_span(planes, plane_count, src_stride, width, height, y, x, width, mag_row, ori_row);
  }
}

}  // namespace ubd::avx2
