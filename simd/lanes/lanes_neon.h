// The NEON lanes (AArch64 and ARMv7): 4 floats (or int32) per vector and the operations the
// family templates (simd/channels/*/*_vector.h) are written in; see simd/lanes/lanes_sse41.h
// for the contract. Only intrinsics that exist on both architectures, except div, which
// ARMv7 NEON lacks and which goes through the VFP unit's IEEE division there.
//
// Include simd/lanes/fp_contract_off.h first in every file that includes this one.
#pragma once

#include <arm_neon.h>

#include <cstdint>

namespace ubd::neon {
// Internal linkage: see simd/lanes/lanes_sse41.h.
namespace {

struct Lanes {
  using V = float32x4_t;
  using I = int32x4_t;
  static constexpr int kLanes = 4;
  static constexpr bool kMaskedTail = false;

  static V load(const float* p) { return vld1q_f32(p); }
  static void store(float* p, V v) { vst1q_f32(p, v); }
  static V splat(float f) { return vdupq_n_f32(f); }
  static V zero() { return vdupq_n_f32(0); }
  static V add(V a, V b) { return vaddq_f32(a, b); }
  static V sub(V a, V b) { return vsubq_f32(a, b); }
  static V mul(V a, V b) { return vmulq_f32(a, b); }
  static V div(V a, V b) {
#if defined(__aarch64__)
    return vdivq_f32(a, b);
#else
    float n[4], d[4];
    vst1q_f32(n, a);
    vst1q_f32(d, b);
    for (int i = 0; i < 4; ++i) n[i] = n[i] / d[i];
    return vld1q_f32(n);
#endif
  }
  static I splat_int(int v) { return vdupq_n_s32(v); }
  static I truncate(V v) { return vcvtq_s32_f32(v); }
  static V to_float(I v) { return vcvtq_f32_s32(v); }

  static I or_where_greater_equal(I pattern, V a, V b, int bit) {
    const uint32x4_t set = vandq_u32(vcgeq_f32(a, b), vdupq_n_u32(static_cast<std::uint32_t>(bit)));
    return vreinterpretq_s32_u32(vorrq_u32(vreinterpretq_u32_s32(pattern), set));
  }
  // table[index] per lane (NEON has no gather: four scalar loads).
  static V lookup(const float* table, I index) {
    float32x4_t r = vdupq_n_f32(table[vgetq_lane_s32(index, 0)]);
    r = vsetq_lane_f32(table[vgetq_lane_s32(index, 1)], r, 1);
    r = vsetq_lane_f32(table[vgetq_lane_s32(index, 2)], r, 2);
    r = vsetq_lane_f32(table[vgetq_lane_s32(index, 3)], r, 3);
    return r;
  }

  // 4 consecutive 4-float cells: out[j] lane c = p[4c + j] (one de-interleaving load).
  static void load_cells_transposed(const float* p, V out[4]) {
    const float32x4x4_t v = vld4q_f32(p);
    for (int j = 0; j < 4; ++j) out[j] = v.val[j];
  }
  // out[j] lane c = table[index[4c + j]].
  static void lookup_cells_transposed(const std::int32_t* i, const float* t, V out[4]) {
    for (int j = 0; j < 4; ++j) {
      V r = vdupq_n_f32(t[i[j]]);
      r = vsetq_lane_f32(t[i[4 + j]], r, 1);
      r = vsetq_lane_f32(t[i[8 + j]], r, 2);
      out[j] = vsetq_lane_f32(t[i[12 + j]], r, 3);
    }
  }

  // The cells of load_cells_transposed in whatever lane order cells_in_order() undoes (the
  // block sums, simd/channels/aggregate/aggregate_vector.h): here the natural order.
  static void load_cells(const float* p, V out[4]) { load_cells_transposed(p, out); }
  static V cells_in_order(V v) { return v; }

  // Lane masks and selections (the orientation histograms); see simd/lanes/lanes_sse41.h.
  using M = uint32x4_t;
  static I zero_above(I b, I last) { return vbslq_s32(vcgtq_s32(b, last), vdupq_n_s32(0), b); }
  static M equal(I a, I b) { return vceqq_s32(a, b); }
  static V bin_value(M in0, V m0, M in1, V m1) {
    const uint32x4_t m1_bits = vandq_u32(in1, vreinterpretq_u32_f32(m1));
    return vreinterpretq_f32_u32(vbslq_u32(in0, vreinterpretq_u32_f32(m0), m1_bits));
  }
  // Comparisons and selection; see simd/lanes/lanes_sse41.h.
  static V min(V a, V b) { return vminq_f32(a, b); }
  static M less(V a, V b) { return vcltq_f32(a, b); }
  static M greater(V a, V b) { return vcgtq_f32(a, b); }
  static M above(V a, V b) { return vmvnq_u32(vcleq_f32(a, b)); }
  static V select(M m, V if_set, V if_clear) { return vbslq_f32(m, if_set, if_clear); }
  static M both(M a, M b) { return vandq_u32(a, b); }

  // For the rcp/rsqrt emulation (simd/channels/approx/approx_vector.h): whether any lane of an
  // int32 comparison mask is set (no vmaxvq on ARMv7). No instructions: vrecpe / vrsqrte
  // return 8-bit estimates that differ from the x86 values the reference carries.
  static bool any(I mask) {
    const int32x2_t folded = vorr_s32(vget_low_s32(mask), vget_high_s32(mask));
    return (vget_lane_s32(folded, 0) | vget_lane_s32(folded, 1)) != 0;
  }

  // For the kernels specified to rounding only (simd/linalg/linalg_vector.h): acc + a * b
  // (vmla, on both targets), and the sum of the lanes (by hand: ARMv7 has no vaddvq).
  static V mul_add(V acc, V a, V b) { return vmlaq_f32(acc, a, b); }
  static float reduce_add(V v) {
    const float32x2_t p = vadd_f32(vget_low_f32(v), vget_high_f32(v));
    return vget_lane_f32(vpadd_f32(p, p), 0);
  }
};

}  // namespace
}  // namespace ubd::neon
