// The AVX-512 orientation histograms: simd/channels/histogram/grad_hist_vector.h bound to the
// AVX-512 lanes, 16 cells at a time, with opmask registers for the per-bin selections.
#include "simd/lanes/fp_contract_off_avx2.h"  // first: the same rule as the AVX2 files (see there)

#include "simd/channels/histogram/grad_hist_vector.h"
#include "simd/channels/table/channel_kernels_avx512.h"
#include "simd/lanes/lanes_avx512.h"

namespace ubd::avx512 {
namespace {

// The lane selections of the histogram (see grad_hist_vector.h).
struct GradHistLanes : Lanes {
  using M = __mmask16;
  static I zero_above(I b, I last) { return _mm512_maskz_mov_epi32(_mm512_cmple_epi32_mask(b, last), b); }
  static M equal(I a, I b) { return _mm512_cmpeq_epi32_mask(a, b); }
  static V bin_value(M in0, V m0, M in1, V m1) { return _mm512_mask_blend_ps(in0, _mm512_maskz_mov_ps(in1, m1), m0); }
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

}  // namespace ubd::avx512
