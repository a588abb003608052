// AVX2 magnitude normalisation mag * rcp(smooth + c), 8 at a time, with the reference's
// reciprocal (simd/channels/approx/approx_avx2.h: its tables, or rcpps where checked to agree): bit-exact.
#include "simd/lanes/fp_contract_off_avx2.h"  // first: see there

#include <immintrin.h>

#include "simd/channels/approx/approx_avx2.h"
#include "simd/channels/table/channel_kernels_avx2.h"

namespace ubd::avx2 {

void grad_mag_norm(float* mag, const float* smooth, std::ptrdiff_t stride, int width, int height,
                   float norm_const) {
  const Approx approx = approx_state();
  const __m256 c = _mm256_set1_ps(norm_const);
  for (int y = 0; y < height; ++y) {
    float* m = mag + y * stride;
    const float* s = smooth + y * stride;
    int x = 0;
    for (; x + 8 <= width; x += 8)
      _mm256_storeu_ps(m + x, _mm256_mul_ps(_mm256_loadu_ps(m + x),
                                            reference_rcp8(_mm256_add_ps(_mm256_loadu_ps(s + x), c), approx)));
    for (; x < width; ++x) m[x] = m[x] * reference_rcp(s[x] + norm_const);
  }
}

namespace portable {

// mag / (smooth + c), correctly rounded: the same bits as scalar::portable on every CPU.
void grad_mag_norm(float* mag, const float* smooth, std::ptrdiff_t stride, int width, int height,
                   float norm_const) {
  const __m256 c = _mm256_set1_ps(norm_const);
  for (int y = 0; y < height; ++y) {
    float* m = mag + y * stride;
    const float* s = smooth + y * stride;
    int x = 0;
    for (; x + 8 <= width; x += 8)
      _mm256_storeu_ps(m + x, _mm256_div_ps(_mm256_loadu_ps(m + x), _mm256_add_ps(_mm256_loadu_ps(s + x), c)));
    for (; x < width; ++x) m[x] = m[x] / (s[x] + norm_const);
  }
}

}  // namespace portable

}  // namespace ubd::avx2
