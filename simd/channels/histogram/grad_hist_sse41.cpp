// The SSE4.1 orientation histograms: simd/channels/histogram/grad_hist_vector.h bound to the
// SSE4.1 lanes, 4 cells at a time (one per lane, a 4 x 4 transpose).
#include "simd/lanes/fp_contract_off_sse41.h"  // first: see there

#include "simd/channels/histogram/grad_hist_vector.h"
#include "simd/channels/table/channel_kernels_sse41.h"
#include "simd/lanes/lanes_sse41.h"

namespace ubd::sse41 {
namespace {

// The lane selections of the histogram (see grad_hist_vector.h).
struct GradHistLanes : Lanes {
  using M = __m128;
  static I zero_above(I b, I last) { return _mm_andnot_si128(_mm_cmpgt_epi32(b, last), b); }
  static M equal(I a, I b) { return _mm_castsi128_ps(_mm_cmpeq_epi32(a, b)); }
  static V bin_value(M in0, V m0, M in1, V m1) { return _mm_blendv_ps(_mm_and_ps(in1, m1), m0, in0); }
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

}  // namespace ubd::sse41
