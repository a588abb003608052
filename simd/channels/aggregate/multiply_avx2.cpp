// AVX2 in-place scaling, 8 at a time (one multiply per element, as scalar: exact).
#include "simd/lanes/fp_contract_off_avx2.h"  // first: see there

#include <immintrin.h>

#include "simd/channels/table/channel_kernels_avx2.h"

namespace ubd::avx2 {

void multiply(float* data, std::ptrdiff_t stride, int width, int height, float factor) {
  const __m256 f = _mm256_set1_ps(factor);
  for (int y = 0; y < height; ++y) {
    float* row = data + y * stride;
    int x = 0;
    for (; x + 8 <= width; x += 8) _mm256_storeu_ps(row + x, _mm256_mul_ps(_mm256_loadu_ps(row + x), f));
    for (; x < width; ++x) row[x] *= factor;
  }
}

}  // namespace ubd::avx2
