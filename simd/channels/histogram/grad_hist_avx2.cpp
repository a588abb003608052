// The AVX2 orientation histograms: simd/channels/histogram/grad_hist_vector.h bound to the
// AVX2 lanes, 8 cells at a time (one per lane, two in-lane 4 x 4 transposes).
#include "simd/lanes/fp_contract_off_avx2.h"  // first: see there

#include "simd/channels/histogram/grad_hist_vector.h"
#include "simd/channels/table/channel_kernels_avx2.h"
#include "simd/lanes/lanes_avx2.h"

namespace ubd::avx2 {
namespace {

// The lane selections of the histogram (see grad_hist_vector.h).
struct GradHistLanes : Lanes {
  using M = __m256;
  static I zero_above(I b, I last) { return _mm256_andnot_si256(_mm256_cmpgt_epi32(b, last), b); }
  static M equal(I a, I b) { return _mm256_castsi256_ps(_mm256_cmpeq_epi32(a, b)); }
  static V bin_value(M in0, V m0, M in1, V m1) { return _mm256_blendv_ps(_mm256_and_ps(in1, m1), m0, in0); }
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

}  // namespace ubd::avx2
