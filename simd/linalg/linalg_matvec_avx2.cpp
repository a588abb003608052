// AVX2+FMA matrix-vector product: four rows per pass share each 8-wide load of x.
#include <immintrin.h>

#include "simd/linalg_kernels.h"

namespace ubd::avx2 {
namespace {
inline float hsum(__m256 v) {
  __m128 h = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
  h = _mm_hadd_ps(h, h);
  h = _mm_hadd_ps(h, h);
  return _mm_cvtss_f32(h);
}
}  // namespace

void matvec(const float* A, std::size_t rows, std::size_t cols, std::size_t row_stride, const float* x, float* y) {
  std::size_t r = 0;
  for (; r + 4 <= rows; r += 4) {
    const float* a0 = A + r * row_stride;
    const float* a1 = a0 + row_stride;
    const float* a2 = a1 + row_stride;
    const float* a3 = a2 + row_stride;
    __m256 s0 = _mm256_setzero_ps(), s1 = _mm256_setzero_ps(), s2 = _mm256_setzero_ps(), s3 = _mm256_setzero_ps();
    std::size_t c = 0;
    for (; c + 8 <= cols; c += 8) {
      const __m256 xv = _mm256_loadu_ps(x + c);
      s0 = _mm256_fmadd_ps(_mm256_loadu_ps(a0 + c), xv, s0);
      s1 = _mm256_fmadd_ps(_mm256_loadu_ps(a1 + c), xv, s1);
      s2 = _mm256_fmadd_ps(_mm256_loadu_ps(a2 + c), xv, s2);
      s3 = _mm256_fmadd_ps(_mm256_loadu_ps(a3 + c), xv, s3);
    }
    float t0 = hsum(s0), t1 = hsum(s1), t2 = hsum(s2), t3 = hsum(s3);
    for (; c < cols; ++c) {
      t0 += a0[c] * x[c];
      t1 += a1[c] * x[c];
      t2 += a2[c] * x[c];
      t3 += a3[c] * x[c];
    }
    y[r] = t0;
    y[r + 1] = t1;
    y[r + 2] = t2;
    y[r + 3] = t3;
  }
  for (; r < rows; ++r) y[r] = dot(A + r * row_stride, x, cols);
}

}  // namespace ubd::avx2
