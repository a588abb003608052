// AVX2 rotation-invariant uniform LBP: 8 interior pixels of a row at a time (the border
// columns and the row tail through the scalar span).
//
// The pattern -> code/9 table is the scalar kernel's own (simd/channels/lbp/lbp_patterns.h). Comparisons
// are the scalar's (neighbour >= centre, false for NaN); the result is a table lookup, so the
// output is bit-exact.
#include "simd/lanes/fp_contract_off_avx2.h"  // first: see there

#include <immintrin.h>

#include "simd/channels/table/channel_kernels_avx2.h"
#include "simd/channels/lbp/lbp_patterns.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::avx2 {

void lbp(const float* gray, std::ptrdiff_t src_stride, int width, int height, float* dst,
         std::ptrdiff_t dst_stride) {
  const float* table = lbp_pattern_values();
  for (int y = 0; y < height; ++y) {
    const float* mid = gray + y * src_stride;
    const float* up = y > 0 ? mid - src_stride : mid;
    const float* down = y < height - 1 ? mid + src_stride : mid;
    float* out = dst + y * dst_stride;
    int x = 0;
    if (width >= 10) {
      scalar::lbp_span(gray, src_stride, width, height, y, 0, 1, out);
      // Interior pixels [1, width - 1) in vectors of 8; the last vector is moved back to end
      // at width - 1 (recomputing up to 7 pixels, identically): only the border is scalar.
      const int last = width - 1 - 8;
      for (x = 1; x <= last + 7; x += 8) {
        if (x > last) x = last;
        const __m256 c = _mm256_loadu_ps(mid + x);
        const __m256 nb[8] = {_mm256_loadu_ps(mid + x + 1), _mm256_loadu_ps(up + x + 1), _mm256_loadu_ps(up + x),
                              _mm256_loadu_ps(up + x - 1),  _mm256_loadu_ps(mid + x - 1), _mm256_loadu_ps(down + x - 1),
                              _mm256_loadu_ps(down + x),    _mm256_loadu_ps(down + x + 1)};
        __m256i pattern = _mm256_setzero_si256();
        for (int p = 0; p < 8; ++p) {
          const __m256i set = _mm256_castps_si256(_mm256_cmp_ps(nb[p], c, _CMP_GE_OQ));
          pattern = _mm256_or_si256(pattern, _mm256_and_si256(set, _mm256_set1_epi32(1 << p)));
        }
        _mm256_storeu_ps(out + x, _mm256_i32gather_ps(table, pattern, 4));
      }
      x = width - 1;
    }
    scalar::lbp_span(gray, src_stride, width, height, y, x, width, out);
  }
}

}  // namespace ubd::avx2
