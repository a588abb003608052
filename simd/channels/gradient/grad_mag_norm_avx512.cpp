// AVX-512 magnitude normalisation mag * rcp(smooth + c), 16 at a time, the row tail as one
// masked vector, with the reference's reciprocal (simd/channels/approx/approx_avx512.h: its tables, or rcpps
// where checked to agree): bit-exact with simd/channels/gradient/grad_mag_norm_scalar.cpp.
#include "simd/lanes/fp_contract_off_avx2.h"  // first: the same rule as the AVX2 files (see there)

#include "simd/channels/approx/approx_avx512.h"
#include "simd/channels/table/channel_kernels_avx512.h"
#include "simd/lanes/intrinsics_avx512.h"

namespace ubd::avx512 {

void grad_mag_norm(float* mag, const float* smooth, std::ptrdiff_t stride, int width, int height,
                   float norm_const) {
  const Approx approx = approx_state();
  const __m512 c = _mm512_set1_ps(norm_const);
  const int tail = width % 16;
  const __mmask16 tail_lanes = static_cast<__mmask16>((1u << tail) - 1);
  for (int y = 0; y < height; ++y) {
    float* m = mag + y * stride;
    const float* s = smooth + y * stride;
    int x = 0;
    for (; x + 16 <= width; x += 16)
      _mm512_storeu_ps(m + x, _mm512_mul_ps(_mm512_loadu_ps(m + x),
                                            reference_rcp16(_mm512_add_ps(_mm512_loadu_ps(s + x), c), approx)));
    if (tail != 0) {
      // Masked-off lanes hold 0 + c: computed (through the scalar path if c is special), never stored.
      const __m512 inv = reference_rcp16(_mm512_add_ps(_mm512_maskz_loadu_ps(tail_lanes, s + x), c), approx);
      _mm512_mask_storeu_ps(m + x, tail_lanes, _mm512_mul_ps(_mm512_maskz_loadu_ps(tail_lanes, m + x), inv));
    }
  }
}

namespace portable {

// mag / (smooth + c), correctly rounded: the same bits as scalar::portable on every CPU.
void grad_mag_norm(float* mag, const float* smooth, std::ptrdiff_t stride, int width, int height,
                   float norm_const) {
  const __m512 c = _mm512_set1_ps(norm_const);
  const int tail = width % 16;
  const __mmask16 tail_lanes = static_cast<__mmask16>((1u << tail) - 1);
  for (int y = 0; y < height; ++y) {
    float* m = mag + y * stride;
    const float* s = smooth + y * stride;
    int x = 0;
    for (; x + 16 <= width; x += 16)
      _mm512_storeu_ps(m + x, _mm512_div_ps(_mm512_loadu_ps(m + x), _mm512_add_ps(_mm512_loadu_ps(s + x), c)));
    if (tail != 0) {
      // Masked-off lanes divide 0 by c: computed, never stored.
      const __m512 d = _mm512_add_ps(_mm512_maskz_loadu_ps(tail_lanes, s + x), c);
      _mm512_mask_storeu_ps(m + x, tail_lanes, _mm512_div_ps(_mm512_maskz_loadu_ps(tail_lanes, m + x), d));
    }
  }
}

}  // namespace portable

}  // namespace ubd::avx512
