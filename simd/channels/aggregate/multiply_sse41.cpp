// SSE4.1 in-place scaling, 4 at a time (one multiply per element, as scalar: exact).
#include "simd/lanes/fp_contract_off_sse41.h"  // first: see there

#include <smmintrin.h>

#include "simd/channels/table/channel_kernels_sse41.h"

namespace ubd::sse41 {

void multiply(float* data, std::ptrdiff_t stride, int width, int height, float factor) {
  const __m128 f = _mm_set1_ps(factor);
  for (int y = 0; y < height; ++y) {
    float* row = data + y * stride;
    int x = 0;
    for (; x + 4 <= width; x += 4) _mm_storeu_ps(row + x, _mm_mul_ps(_mm_loadu_ps(row + x), f));
    for (; x < width; ++x) row[x] *= factor;
  }
}

}  // namespace ubd::sse41
