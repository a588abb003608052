// SSE4.1 magnitude normalisation mag * rcp(smooth + c), 4 at a time, with the reference's
// reciprocal (simd/channels/approx/approx_sse41.h: its tables, or rcpps where checked to agree): bit-exact.
#include "simd/lanes/fp_contract_off_sse41.h"  // first: see there

#include <smmintrin.h>

#include "simd/channels/approx/approx_sse41.h"
#include "simd/channels/table/channel_kernels_sse41.h"

namespace ubd::sse41 {

void grad_mag_norm(float* mag, const float* smooth, std::ptrdiff_t stride, int width, int height,
                   float norm_const) {
  const Approx approx = approx_state();
  const __m128 c = _mm_set1_ps(norm_const);
  for (int y = 0; y < height; ++y) {
    float* m = mag + y * stride;
    const float* s = smooth + y * stride;
    int x = 0;
    for (; x + 4 <= width; x += 4)
      _mm_storeu_ps(m + x, _mm_mul_ps(_mm_loadu_ps(m + x),
                                            reference_rcp4(_mm_add_ps(_mm_loadu_ps(s + x), c), approx)));
    for (; x < width; ++x) m[x] = m[x] * reference_rcp(s[x] + norm_const);
  }
}

namespace portable {

// mag / (smooth + c), correctly rounded: the same bits as scalar::portable on every CPU.
void grad_mag_norm(float* mag, const float* smooth, std::ptrdiff_t stride, int width, int height,
                   float norm_const) {
  const __m128 c = _mm_set1_ps(norm_const);
  for (int y = 0; y < height; ++y) {
    float* m = mag + y * stride;
    const float* s = smooth + y * stride;
    int x = 0;
    for (; x + 4 <= width; x += 4)
      _mm_storeu_ps(m + x, _mm_div_ps(_mm_loadu_ps(m + x), _mm_add_ps(_mm_loadu_ps(s + x), c)));
    for (; x < width; ++x) m[x] = m[x] / (s[x] + norm_const);
  }
}

}  // namespace portable

}  // namespace ubd::sse41
