// NEON matrix-vector product: four rows per pass share each 4-wide load of x.
#include <arm_neon.h>

#include "simd/linalg_kernels.h"

namespace ubd::neon {
namespace {
inline float hsum(float32x4_t v) {
  const float32x2_t p = vadd_f32(vget_low_f32(v), vget_high_f32(v));
  return vget_lane_f32(vpadd_f32(p, p), 0);
}
}  // namespace

void matvec(const float* A, std::size_t rows, std::size_t cols, std::size_t row_stride, const float* x, float* y) {
  std::size_t r = 0;
  for (; r + 4 <= rows; r += 4) {
    const float* a0 = A + r * row_stride;
    const float* a1 = a0 + row_stride;
    const float* a2 = a1 + row_stride;
    const float* a3 = a2 + row_stride;
    float32x4_t s0 = vdupq_n_f32(0.0f), s1 = s0, s2 = s0, s3 = s0;
    std::size_t c = 0;
    for (; c + 4 <= cols; c += 4) {
      const float32x4_t xv = vld1q_f32(x + c);
      s0 = vmlaq_f32(s0, vld1q_f32(a0 + c), xv);
      s1 = vmlaq_f32(s1, vld1q_f32(a1 + c), xv);
      s2 = vmlaq_f32(s2, vld1q_f32(a2 + c), xv);
      s3 = vmlaq_f32(s3, vld1q_f32(a3 + c), xv);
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

}  // namespace ubd::neon
