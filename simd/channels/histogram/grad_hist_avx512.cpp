// AVX-512 orientation histograms: the schedule of simd/channels/histogram/grad_hist_vector.h, 16 cells per
// vector, with opmask registers for the per-bin selections. Bit-exact with
// simd/channels/histogram/grad_hist_scalar.cpp (see simd/channels/histogram/grad_hist_vector.h for why).
#include "simd/lanes/fp_contract_off_avx2.h"  // first: the same rule as the AVX2 files (see there)

#include "simd/channels/table/channel_kernels_avx512.h"
#include "simd/lanes/intrinsics_avx512.h"
#include "simd/channels/histogram/grad_hist_vector.h"

namespace ubd::avx512 {
namespace {

struct Lanes {
  using V = __m512;
  using I = __m512i;
  using M = __mmask16;
  static constexpr int kLanes = 16;
  // out[j] lane c = p[4c + j]: lanes 0-7 from p[0..31], 8-15 from p[32..63].
  static void load_cells_transposed(const float* p, V out[4]) {
    const V a0 = _mm512_loadu_ps(p), a1 = _mm512_loadu_ps(p + 16), a2 = _mm512_loadu_ps(p + 32),
            a3 = _mm512_loadu_ps(p + 48);
    for (int j = 0; j < 4; ++j) {
      const __m512i pick = _mm512_add_epi32(_mm512_setr_epi32(0, 4, 8, 12, 16, 20, 24, 28, 0, 4, 8, 12, 16, 20, 24, 28),
                                            _mm512_set1_epi32(j));
      const V low = _mm512_permutex2var_ps(a0, pick, a1), high = _mm512_permutex2var_ps(a2, pick, a3);
      out[j] = _mm512_shuffle_f32x4(low, high, _MM_SHUFFLE(1, 0, 1, 0));
    }
  }
  static void lookup_cells_transposed(const std::int32_t* i, const float* t, V out[4]) {
    for (int j = 0; j < 4; ++j)
      out[j] = _mm512_setr_ps(t[i[j]], t[i[4 + j]], t[i[8 + j]], t[i[12 + j]], t[i[16 + j]], t[i[20 + j]],
                              t[i[24 + j]], t[i[28 + j]], t[i[32 + j]], t[i[36 + j]], t[i[40 + j]], t[i[44 + j]],
                              t[i[48 + j]], t[i[52 + j]], t[i[56 + j]], t[i[60 + j]]);
  }
  static V zero() { return _mm512_setzero_ps(); }
  static V splat(float f) { return _mm512_set1_ps(f); }
  static I splat_int(int v) { return _mm512_set1_epi32(v); }
  static V mul(V a, V b) { return _mm512_mul_ps(a, b); }
  static V sub(V a, V b) { return _mm512_sub_ps(a, b); }
  static V add(V a, V b) { return _mm512_add_ps(a, b); }
  static void store(float* p, V v) { _mm512_storeu_ps(p, v); }
  static I truncate(V v) { return _mm512_cvttps_epi32(v); }
  static V to_float(I v) { return _mm512_cvtepi32_ps(v); }
  static I zero_above(I b, I last) { return _mm512_maskz_mov_epi32(_mm512_cmple_epi32_mask(b, last), b); }
  static M equal(I a, I b) { return _mm512_cmpeq_epi32_mask(a, b); }
  static V bin_value(M in0, V m0, M in1, V m1) { return _mm512_mask_blend_ps(in0, _mm512_maskz_mov_ps(in1, m1), m0); }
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

}  // namespace ubd::avx512
