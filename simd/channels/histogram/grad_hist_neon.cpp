// The NEON orientation histograms: simd/channels/histogram/grad_hist_vector.h bound to the
// NEON lanes, 4 cells at a time (one per lane: vld4q_f32 de-interleaves "pixel j of 4 cells").
#include "simd/lanes/fp_contract_off_neon.h"  // first: see there

#include "simd/channels/histogram/grad_hist_vector.h"
#include "simd/channels/table/channel_kernels_neon.h"
#include "simd/lanes/lanes_neon.h"

namespace ubd::neon {
namespace {

// The lane selections of the histogram (see grad_hist_vector.h).
struct GradHistLanes : Lanes {
  using M = uint32x4_t;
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
  grad_hist_vector::grad_hist<GradHistLanes>(mag, ori, src_stride, width, height, bin, orient_count, hist,
                                             hist_stride, hist_channel_stride);
}

void grad_hist_acos_index(const float* mag, const std::int32_t* acos_index, std::ptrdiff_t src_stride, int width,
                          int height, int bin, int orient_count, float* hist, std::ptrdiff_t hist_stride,
                          std::size_t hist_channel_stride) {
  grad_hist_vector::grad_hist_acos_index<GradHistLanes>(mag, acos_index, src_stride, width, height, bin,
                                                        orient_count, hist, hist_stride, hist_channel_stride);
}

}  // namespace ubd::neon
