// SSE4.1 rotation-invariant uniform LBP: 4 interior pixels of a row at a time (the border
// columns and the row tail through the scalar span).
//
// The pattern -> code/9 table is the scalar kernel's own (simd/channels/lbp/lbp_patterns.h). Comparisons
// are the scalar's (neighbour >= centre, false for NaN); the result is a table lookup, so the
// output is bit-exact.
#include "simd/lanes/fp_contract_off_sse41.h"  // first: see there

#include <smmintrin.h>

#include "simd/channels/approx/approx_sse41.h"  // lookup4
#include "simd/channels/table/channel_kernels_sse41.h"
#include "simd/channels/lbp/lbp_patterns.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::sse41 {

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
        const __m128 c = _mm_loadu_ps(mid + x);
        const __m128 nb[8] = {_mm_loadu_ps(mid + x + 1), _mm_loadu_ps(up + x + 1), _mm_loadu_ps(up + x),
                              _mm_loadu_ps(up + x - 1),  _mm_loadu_ps(mid + x - 1), _mm_loadu_ps(down + x - 1),
                              _mm_loadu_ps(down + x),    _mm_loadu_ps(down + x + 1)};
        __m128i pattern = _mm_setzero_si128();
        for (int p = 0; p < 8; ++p) {
          const __m128i set = _mm_castps_si128(_mm_cmpge_ps(nb[p], c));
          pattern = _mm_or_si128(pattern, _mm_and_si128(set, _mm_set1_epi32(1 << p)));
        }
        _mm_storeu_ps(out + x, lookup4(table, pattern));
      }
      x = width - 1;
    }
    scalar::lbp_span(gray, src_stride, width, height, y, x, width, out);
  }
}

}  // namespace ubd::sse41
