// NEON magnitude normalisation mag * rcp(smooth + c), 4 at a time, with the reference's
// reciprocal from its tables (simd/channels/approx/approx_neon.h): bit-exact with scalar.
#include "simd/lanes/fp_contract_off_neon.h"  // first: see there

#include <arm_neon.h>

#include "simd/channels/approx/approx_neon.h"
#include "simd/channels/table/channel_kernels_neon.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::neon {

void grad_mag_norm(float* mag, const float* smooth, std::ptrdiff_t stride, int width, int height,
                   float norm_const) {
  const std::uint32_t* rcp_table = rcp_mantissa_table();
  const float32x4_t c = vdupq_n_f32(norm_const);
  for (int y = 0; y < height; ++y) {
    float* m = mag + y * stride;
    const float* s = smooth + y * stride;
    int x = 0;
    for (; x + 4 <= width; x += 4)
      vst1q_f32(m + x, vmulq_f32(vld1q_f32(m + x), reference_rcp4(vaddq_f32(vld1q_f32(s + x), c), rcp_table)));
    for (; x < width; ++x) m[x] = m[x] * reference_rcp(s[x] + norm_const);
  }
}

namespace portable {

// mag / (smooth + c), correctly rounded: vdivq on AArch64; ARMv7 NEON has no division, so
// there the scalar kernel (the VFP unit's IEEE division).
void grad_mag_norm(float* mag, const float* smooth, std::ptrdiff_t stride, int width, int height,
                   float norm_const) {
#if defined(__aarch64__)
  const float32x4_t c = vdupq_n_f32(norm_const);
  for (int y = 0; y < height; ++y) {
    float* m = mag + y * stride;
    const float* s = smooth + y * stride;
    int x = 0;
    for (; x + 4 <= width; x += 4) vst1q_f32(m + x, vdivq_f32(vld1q_f32(m + x), vaddq_f32(vld1q_f32(s + x), c)));
    for (; x < width; ++x) m[x] = m[x] / (s[x] + norm_const);
  }
#else
  scalar::portable::grad_mag_norm(mag, smooth, stride, width, height, norm_const);
#endif
}

}  // namespace portable

}  // namespace ubd::neon
