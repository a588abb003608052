// NEON separable resampling: the schedule of simd/resample/resample_vector.h, 4 lanes, bit-exact with
// simd/resample/resample_scalar.cpp (see there for the operations). ARMv7 and AArch64 alike.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include <arm_neon.h>

#include "simd/channels/table/channel_kernels_named.h"
#include "simd/resample/resample_vector.h"
#include "simd/lanes/lanes_neon.h"

namespace ubd::neon {
namespace {

struct ResampleLanes : Lanes {
  static void load_transposed(const float* const (&rows)[4], int j, V (&v)[4]) {
    for (int k = 0; k < 4; ++k) v[k] = vld1q_f32(rows[k] + j);
    transpose(v);
  }
  static void store_transposed(V (&v)[4], float* const (&rows)[4], int j) {
    transpose(v);
    for (int k = 0; k < 4; ++k) vst1q_f32(rows[k] + j, v[k]);
  }
  static void transpose(V (&r)[4]) {
    const float32x4x2_t t01 = vtrnq_f32(r[0], r[1]);  // (a0 b0 a2 b2) (a1 b1 a3 b3)
    const float32x4x2_t t23 = vtrnq_f32(r[2], r[3]);  // (c0 d0 c2 d2) (c1 d1 c3 d3)
    r[0] = vcombine_f32(vget_low_f32(t01.val[0]), vget_low_f32(t23.val[0]));
    r[1] = vcombine_f32(vget_low_f32(t01.val[1]), vget_low_f32(t23.val[1]));
    r[2] = vcombine_f32(vget_high_f32(t01.val[0]), vget_high_f32(t23.val[0]));
    r[3] = vcombine_f32(vget_high_f32(t01.val[1]), vget_high_f32(t23.val[1]));
  }
  static V halve(const float* p, V w0, V w1) {
    const float32x4x2_t pairs = vld2q_f32(p);  // even samples, odd samples
    return vaddq_f32(vmulq_f32(pairs.val[0], w0), vmulq_f32(pairs.val[1], w1));
  }
};

}  // namespace

void resample(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, const ResampleAxis& x,
              const ResampleAxis& y, float ratio, float* scratch) {
  resample_vector::resample<ResampleLanes>(src, src_stride, dst, dst_stride, x, y, ratio, scratch);
}

}  // namespace ubd::neon
