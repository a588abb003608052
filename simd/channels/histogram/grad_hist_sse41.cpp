// SSE4.1 orientation histograms: the schedule of simd/channels/histogram/grad_hist_vector.h, 4 cells at a time
// (one per lane, a 4 x 4 transpose: transpose4_sse41.h), bit-exact with simd/channels/histogram/grad_hist_scalar.cpp.
#include "simd/lanes/fp_contract_off_sse41.h"  // first: see there

#include <smmintrin.h>

#include "simd/channels/histogram/grad_hist_vector.h"
#include "simd/channels/table/channel_kernels_sse41.h"
#include "simd/channels/histogram/transpose4_sse41.h"

namespace ubd::sse41 {
namespace {

struct Lanes {
  using V = __m128;
  using I = __m128i;
  using M = __m128;
  static constexpr int kLanes = 4;
  static void load_cells_transposed(const float* p, V out[4]) { sse41::load_cells_transposed(p, out); }
  static void lookup_cells_transposed(const std::int32_t* i, const float* t, V out[4]) {
    for (int j = 0; j < 4; ++j) out[j] = _mm_setr_ps(t[i[j]], t[i[4 + j]], t[i[8 + j]], t[i[12 + j]]);
  }
  static V zero() { return _mm_setzero_ps(); }
  static V splat(float f) { return _mm_set1_ps(f); }
  static I splat_int(int v) { return _mm_set1_epi32(v); }
  static V mul(V a, V b) { return _mm_mul_ps(a, b); }
  static V sub(V a, V b) { return _mm_sub_ps(a, b); }
  static V add(V a, V b) { return _mm_add_ps(a, b); }
  static void store(float* p, V v) { _mm_storeu_ps(p, v); }
  static I truncate(V v) { return _mm_cvttps_epi32(v); }
  static V to_float(I v) { return _mm_cvtepi32_ps(v); }
  static I zero_above(I b, I last) { return _mm_andnot_si128(_mm_cmpgt_epi32(b, last), b); }
  static M equal(I a, I b) { return _mm_castsi128_ps(_mm_cmpeq_epi32(a, b)); }
  static V bin_value(M in0, V m0, M in1, V m1) { return _mm_blendv_ps(_mm_and_ps(in1, m1), m0, in0); }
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

}  // namespace ubd::sse41
