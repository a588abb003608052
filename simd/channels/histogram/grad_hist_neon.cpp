// NEON orientation histograms: the schedule of simd/channels/histogram/grad_hist_vector.h, 4 cells at a time
// (one per lane: vld4q_f32 de-interleaves "pixel j of 4 cells"), bit-exact with
// simd/channels/histogram/grad_hist_scalar.cpp.
#include "simd/lanes/fp_contract_off_neon.h"  // first: see there

#include <arm_neon.h>

#include "simd/channels/histogram/grad_hist_vector.h"
#include "simd/channels/table/channel_kernels_neon.h"

namespace ubd::neon {
namespace {

struct Lanes {
  using V = float32x4_t;
  using I = int32x4_t;
  using M = uint32x4_t;
  static constexpr int kLanes = 4;
  static void load_cells_transposed(const float* p, V out[4]) {
    const float32x4x4_t v = vld4q_f32(p);
    for (int j = 0; j < 4; ++j) out[j] = v.val[j];
  }
  static void lookup_cells_transposed(const std::int32_t* i, const float* t, V out[4]) {
    for (int j = 0; j < 4; ++j) {
      V r = vdupq_n_f32(t[i[j]]);
      r = vsetq_lane_f32(t[i[4 + j]], r, 1);
      r = vsetq_lane_f32(t[i[8 + j]], r, 2);
      out[j] = vsetq_lane_f32(t[i[12 + j]], r, 3);
    }
  }
  static V zero() { return vdupq_n_f32(0); }
  static V splat(float f) { return vdupq_n_f32(f); }
  static I splat_int(int v) { return vdupq_n_s32(v); }
  static V mul(V a, V b) { return vmulq_f32(a, b); }
  static V sub(V a, V b) { return vsubq_f32(a, b); }
  static V add(V a, V b) { return vaddq_f32(a, b); }
  static void store(float* p, V v) { vst1q_f32(p, v); }
  static I truncate(V v) { return vcvtq_s32_f32(v); }
  static V to_float(I v) { return vcvtq_f32_s32(v); }
  static I zero_above(I b, I last) { return vbslq_s32(vcgtq_s32(b, last), vdupq_n_s32(0), b); }
  static M equal(I a, I b) { return vceqq_s32(a, b); }
  static V bin_value(M in0, V m0, M in1, V m1) {
    const uint32x4_t m1_bits = vandq_u32(in1, vreinterpretq_u32_f32(m1));
    return vreinterpretq_f32_u32(vbslq_u32(in0, vreinterpretq_u32_f32(m0), m1_bits));
  }
};

}  // namespace

void grad_hist(const float* mag, const float* ori, std::ptrdiff_t src_stride, int width, int height, int bin,
               int orient_count, float* hist, std::ptrdiff_t hist_stride, std::size_t hist_channel_stride) {
  grad_hist_vector::grad_hist<Lanes>(mag, ori, src_stride, width, height, bin, orient_count, hist, hist_stride,
                                     hist_channel_stride);
}

void grad_hist_acos_index(const float* mag, const std::int32_t* acos_index, std::ptrdiff_t src_stride, int width,
                          int height, int bin, int orient_count, float* hist, std::ptrdiff_t hist_stride,
                          std::size_t hist_channel_stride) {
  grad_hist_vector::grad_hist_acos_index<Lanes>(mag, acos_index, src_stride, width, height, bin, orient_count, hist,
                                                hist_stride, hist_channel_stride);
}

}  // namespace ubd::neon
