// The NEON operations of the gradient magnitude and orientation schedule
// (simd/channels/gradient/grad_mag_vector.h: 4 pixels of a row at a time, bit-exact with
// simd/channels/gradient/grad_mag_scalar.cpp), bound in the NEON channel tables
// (simd/channels/table/channel_table_neon.cpp). rsqrt/rcp come from the reference tables by four loads each
// (simd/channels/approx/approx_vector.h: vrsqrte/vrecpe give other values).
//
// Include simd/lanes/fp_contract_off.h first in every file that includes this one.
#pragma once

#include <arm_neon.h>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "simd/channels/approx/approx_vector.h"
#include "simd/lanes/lanes_neon.h"

namespace ubd::neon {
// Internal linkage: see simd/lanes/lanes_sse41.h.
namespace {

// The gradient schedule's operations beyond the lanes (simd/channels/gradient/grad_mag_vector.h).
struct GradMagLanes : approx_vector::Approximations<Lanes, approx_state> {
  // memcpy: the angle mode stores the indices into the float orientation row (no aliasing
  // question for the optimiser); compiles to one vector store.
  static void store_index(std::int32_t* p, I v) { std::memcpy(p, &v, sizeof v); }
  // The blend itself: vmaxq would return a NaN candidate where the blend keeps `best`.
  static V keep_larger(V candidate, V best, M wins) { return vbslq_f32(wins, candidate, best); }
  static V previous_or_self(V v) { return vextq_f32(vdupq_lane_f32(vget_low_f32(v), 0), v, 3); }
  static V next_or_self(V v) { return vextq_f32(v, vdupq_lane_f32(vget_high_f32(v), 1), 1); }
  // (int) conversion as x86's cvttps (the scalar rule): NaN and |v| >= 2^31 give INT_MIN
  // (vcvtq alone saturates, and gives 0 for NaN).
  static I truncate(V v) {
    const uint32x4_t in_range = vcagtq_f32(vdupq_n_f32(2147483648.0f), v);  // |v| < 2^31, false for NaN
    return vbslq_s32(in_range, vcvtq_s32_f32(v), vdupq_n_s32(std::numeric_limits<std::int32_t>::min()));
  }
  static V xor_sign_of(V v, V s) {
    return vreinterpretq_f32_u32(
        veorq_u32(vreinterpretq_u32_f32(v), vandq_u32(vreinterpretq_u32_f32(s), vdupq_n_u32(0x80000000u))));
  }
  static I clamp(I v, int lo, int hi) { return vminq_s32(vmaxq_s32(v, vdupq_n_s32(lo)), vdupq_n_s32(hi)); }
  static bool any_inf_or_nan(V m2) {
    return Lanes::any(vreinterpretq_s32_u32(vcgeq_u32(vreinterpretq_u32_f32(m2), vdupq_n_u32(0x7f800000u))));
  }
  static M below_smallest_normal(V m2) { return vcltq_u32(vreinterpretq_u32_f32(m2), vdupq_n_u32(0x00800000u)); }
#if defined(__aarch64__)
  // Correctly rounded (IEEE) on AArch64, as on x86 (portable arithmetic).
  static V sqrt(V x) { return vsqrtq_f32(x); }
  static V div(V a, V b) { return vdivq_f32(a, b); }
#else
  // ARMv7 NEON has neither instruction (and flushes denormals): the VFP unit's IEEE sqrt and
  // division, lane by lane.
  static V sqrt(V x) {
    float v[4];
    vst1q_f32(v, x);
    for (float& e : v) e = std::sqrt(e);
    return vld1q_f32(v);
  }
  static V div(V a, V b) {
    float n[4], d[4];
    vst1q_f32(n, a);
    vst1q_f32(d, b);
    for (int i = 0; i < 4; ++i) n[i] /= d[i];
    return vld1q_f32(n);
  }
#endif
};

}  // namespace
}  // namespace ubd::neon
