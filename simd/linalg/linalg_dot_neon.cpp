// NEON dot product (aarch64 and ARMv7): two 4-wide partial sums, scalar tail.
// vmlaq_f32 (not fused) exists on both targets; the horizontal sum is done by hand for ARMv7.
#include <arm_neon.h>

#include "simd/linalg_kernels.h"

namespace ubd::neon {
namespace {
inline float hsum(float32x4_t v) {
  const float32x2_t p = vadd_f32(vget_low_f32(v), vget_high_f32(v));
  return vget_lane_f32(vpadd_f32(p, p), 0);
}
}  // namespace

float dot(const float* a, const float* b, std::size_t n) {
  float32x4_t s0 = vdupq_n_f32(0.0f), s1 = vdupq_n_f32(0.0f);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    s0 = vmlaq_f32(s0, vld1q_f32(a + i), vld1q_f32(b + i));
    s1 = vmlaq_f32(s1, vld1q_f32(a + i + 4), vld1q_f32(b + i + 4));
  }
  for (; i + 4 <= n; i += 4) s0 = vmlaq_f32(s0, vld1q_f32(a + i), vld1q_f32(b + i));
  float total = hsum(vaddq_f32(s0, s1));
  for (; i < n; ++i) total += a[i] * b[i];
  return total;
}

}  // namespace ubd::neon
