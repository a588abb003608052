// AVX-512 gradient magnitude and orientation: the schedule of simd/channels/gradient/grad_mag_vector.h, 16
// pixels of a row at a time, with opmask registers for the lane selections. Bit-exact with
// simd/channels/gradient/grad_mag_scalar.cpp (see simd/channels/gradient/grad_mag_vector.h for why). rsqrt/rcp are
// rsqrtps/rcpps where this CPU's were checked to give the reference table values, else table gathers
// (simd/channels/approx/approx_avx512.h).
#include "simd/lanes/fp_contract_off_avx2.h"  // first: the same rule as the AVX2 files (see there)

#include "simd/channels/approx/approx_avx512.h"
#include "simd/channels/table/channel_kernels_avx512.h"
#include "simd/lanes/intrinsics_avx512.h"
#include "simd/channels/gradient/grad_mag_vector.h"

namespace ubd::avx512 {
namespace {

struct Lanes {
  using V = __m512;
  using I = __m512i;
  using M = __mmask16;
  using Approx = avx2::Approx;
  static constexpr int kLanes = 16;
  static V load(const float* p) { return _mm512_loadu_ps(p); }
  static void store(float* p, V v) { _mm512_storeu_ps(p, v); }
  static void store_index(std::int32_t* p, I v) { _mm512_storeu_si512(p, v); }
  static V splat(float f) { return _mm512_set1_ps(f); }
  static V sub(V a, V b) { return _mm512_sub_ps(a, b); }
  static V mul(V a, V b) { return _mm512_mul_ps(a, b); }
  static V add(V a, V b) { return _mm512_add_ps(a, b); }
  // vminps returns its second operand when either is NaN: non-NaN for the constant clamp.
  static V min(V a, V b) { return _mm512_min_ps(a, b); }
  static M greater(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_GT_OQ); }
  static M less(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_LT_OQ); }
  static V select(M m, V if_set, V if_clear) { return _mm512_mask_blend_ps(m, if_clear, if_set); }
  static V keep_larger(V candidate, V best, M wins) { return _mm512_mask_mov_ps(best, wins, candidate); }
  static V previous_or_self(V v) {
    return _mm512_permutexvar_ps(_mm512_setr_epi32(0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14), v);
  }
  static V next_or_self(V v) {
    return _mm512_permutexvar_ps(_mm512_setr_epi32(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 15), v);
  }
  // vcvttps2dq gives 0x80000000 for NaN and out-of-range lanes, as the AVX2 and scalar x86 forms.
  static I truncate(V v) { return _mm512_cvttps_epi32(v); }
  static V xor_sign_of(V v, V s) {
    return _mm512_castsi512_ps(_mm512_ternarylogic_epi32(_mm512_castps_si512(v), _mm512_castps_si512(s),
                                                         _mm512_set1_epi32(static_cast<int>(0x80000000u)), 0x78));
  }
  static I clamp(I v, int lo, int hi) {
    return _mm512_min_epi32(_mm512_max_epi32(v, _mm512_set1_epi32(lo)), _mm512_set1_epi32(hi));
  }
  static Approx approx() { return approx_state(); }
  static bool any_inf_or_nan(V m2) {
    return _mm512_cmpge_epu32_mask(_mm512_castps_si512(m2), _mm512_set1_epi32(0x7f800000)) != 0;
  }
  static M below_smallest_normal(V m2) {
    return _mm512_cmplt_epi32_mask(_mm512_castps_si512(m2), _mm512_set1_epi32(0x00800000));
  }
  static V reference_rsqrt(V x, const Approx& a) { return reference_rsqrt16(x, a); }
  static V reference_rcp(V x, const Approx& a) { return reference_rcp16(x, a); }
  static V rsqrt_positive_normal(V x, const Approx& a) { return rsqrt_positive_normal16(x, a); }
  static V rcp_normal(V x, const Approx& a) { return rcp_positive_normal16(x, a); }
  // Correctly rounded (IEEE), so the same bits on every x86 CPU (portable arithmetic).
  static V sqrt(V x) { return _mm512_sqrt_ps(x); }
  static V div(V a, V b) { return _mm512_div_ps(a, b); }
};

}  // namespace

void grad_mag_band(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int rows,
                   bool row_above, bool row_below, float* mag, float* ori, std::ptrdiff_t dst_stride) {
  grad_mag_vector::grad_mag_band<Lanes>(planes, plane_count, src_stride, width, rows, row_above, row_below, mag, ori,
                                        dst_stride);
}

void grad_mag_band_acos_index(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width,
                              int rows, bool row_above, bool row_below, float* mag, std::int32_t* acos_index,
                              std::ptrdiff_t dst_stride) {
  grad_mag_vector::grad_mag_band_acos_index<Lanes>(planes, plane_count, src_stride, width, rows, row_above, row_below,
                                                   mag, acos_index, dst_stride);
}

void grad_mag(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height,
              float* mag, float* ori, std::ptrdiff_t dst_stride) {
  grad_mag_band(planes, plane_count, src_stride, width, height, false, false, mag, ori, dst_stride);
}

namespace portable {

void grad_mag_band(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int rows,
                   bool row_above, bool row_below, float* mag, float* ori, std::ptrdiff_t dst_stride) {
  grad_mag_vector::grad_mag_band<Lanes, true>(planes, plane_count, src_stride, width, rows, row_above, row_below, mag,
                                              ori, dst_stride);
}

void grad_mag_band_acos_index(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width,
                              int rows, bool row_above, bool row_below, float* mag, std::int32_t* acos_index,
                              std::ptrdiff_t dst_stride) {
  grad_mag_vector::grad_mag_band_acos_index<Lanes, true>(planes, plane_count, src_stride, width, rows, row_above,
                                                         row_below, mag, acos_index, dst_stride);
}

void grad_mag(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height,
              float* mag, float* ori, std::ptrdiff_t dst_stride) {
  grad_mag_band(planes, plane_count, src_stride, width, height, false, false, mag, ori, dst_stride);
}

}  // namespace portable

}  // namespace ubd::avx512
