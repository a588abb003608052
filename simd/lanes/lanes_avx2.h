// The AVX2 lanes: 8 floats (or int32) per vector and the operations the family templates
// (simd/channels/*/*_vector.h) are written in; see simd/lanes/lanes_sse41.h for the contract.
//
// Include simd/lanes/fp_contract_off.h first in every file that includes this one.
#pragma once

#include <immintrin.h>

#include <cstdint>

namespace ubd::avx2 {
// Internal linkage: see simd/lanes/lanes_sse41.h.
namespace {

struct Lanes {
  using V = __m256;
  using I = __m256i;
  static constexpr int kLanes = 8;
  static constexpr bool kMaskedTail = false;

  static V load(const float* p) { return _mm256_loadu_ps(p); }
  static void store(float* p, V v) { _mm256_storeu_ps(p, v); }
  static V splat(float f) { return _mm256_set1_ps(f); }
  static V zero() { return _mm256_setzero_ps(); }
  static V add(V a, V b) { return _mm256_add_ps(a, b); }
  static V sub(V a, V b) { return _mm256_sub_ps(a, b); }
  static V mul(V a, V b) { return _mm256_mul_ps(a, b); }
  static V div(V a, V b) { return _mm256_div_ps(a, b); }
  static I splat_int(int v) { return _mm256_set1_epi32(v); }
  static I truncate(V v) { return _mm256_cvttps_epi32(v); }
  static V to_float(I v) { return _mm256_cvtepi32_ps(v); }

  static I or_where_greater_equal(I pattern, V a, V b, int bit) {
    const I set = _mm256_castps_si256(_mm256_cmp_ps(a, b, _CMP_GE_OQ));
    return _mm256_or_si256(pattern, _mm256_and_si256(set, _mm256_set1_epi32(bit)));
  }
  static V lookup(const float* table, I index) { return _mm256_i32gather_ps(table, index, 4); }

  // 8 consecutive 4-float cells: out[j] lane c = p[4c + j], c = 0..7.
  static void load_cells_transposed(const float* p, V out[4]) {
    // Row i of each 128-bit lane: cell i (low lane) and cell i + 4 (high lane), so that the
    // in-lane 4 x 4 transpose leaves cells 0..3 in the low lane and 4..7 in the high one.
    V r[4];
    for (int i = 0; i < 4; ++i)
      r[i] = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(p + 4 * i)), _mm_loadu_ps(p + 16 + 4 * i), 1);
    transpose_halves(r, out);
  }
  // 4 x 4 transposes within each 128-bit half: out[s] half h lane k = in[k] half h lane s.
  static void transpose_halves(const V in[4], V out[4]) {
    const V t0 = _mm256_unpacklo_ps(in[0], in[1]), t1 = _mm256_unpackhi_ps(in[0], in[1]);
    const V t2 = _mm256_unpacklo_ps(in[2], in[3]), t3 = _mm256_unpackhi_ps(in[2], in[3]);
    out[0] = _mm256_castpd_ps(_mm256_unpacklo_pd(_mm256_castps_pd(t0), _mm256_castps_pd(t2)));
    out[1] = _mm256_castpd_ps(_mm256_unpackhi_pd(_mm256_castps_pd(t0), _mm256_castps_pd(t2)));
    out[2] = _mm256_castpd_ps(_mm256_unpacklo_pd(_mm256_castps_pd(t1), _mm256_castps_pd(t3)));
    out[3] = _mm256_castpd_ps(_mm256_unpackhi_pd(_mm256_castps_pd(t1), _mm256_castps_pd(t3)));
  }
  // out[j] lane c = table[index[4c + j]] (plain loads: a gather was slower on the CPUs measured).
  static void lookup_cells_transposed(const std::int32_t* i, const float* t, V out[4]) {
    for (int j = 0; j < 4; ++j)
      out[j] = _mm256_setr_ps(t[i[j]], t[i[4 + j]], t[i[8 + j]], t[i[12 + j]], t[i[16 + j]], t[i[20 + j]], t[i[24 + j]],
                              t[i[28 + j]]);
  }

  // The cells of load_cells_transposed in whatever lane order cells_in_order() undoes (the
  // block sums, simd/channels/aggregate/aggregate_vector.h): here the natural order.
  static void load_cells(const float* p, V out[4]) { load_cells_transposed(p, out); }
  static V cells_in_order(V v) { return v; }

  // Lane masks and selections (the orientation histograms); see simd/lanes/lanes_sse41.h.
  using M = __m256;
  static I zero_above(I b, I last) { return _mm256_andnot_si256(_mm256_cmpgt_epi32(b, last), b); }
  static M equal(I a, I b) { return _mm256_castsi256_ps(_mm256_cmpeq_epi32(a, b)); }
  static V bin_value(M in0, V m0, M in1, V m1) { return _mm256_blendv_ps(_mm256_and_ps(in1, m1), m0, in0); }
  // Comparisons and selection; see simd/lanes/lanes_sse41.h.
  static V min(V a, V b) { return _mm256_min_ps(a, b); }
  static M less(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_LT_OQ); }
  static M greater(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
  static M above(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_NLE_UQ); }
  static V select(M m, V if_set, V if_clear) { return _mm256_blendv_ps(if_clear, if_set, m); }
  static M both(M a, M b) { return _mm256_and_ps(a, b); }

  // For the rcp/rsqrt emulation (simd/channels/approx/approx_vector.h); see simd/lanes/lanes_sse41.h.
  static bool any(I mask) { return !_mm256_testz_si256(mask, mask); }
  static I gather_int(const std::int32_t* table, I index) { return _mm256_i32gather_epi32(table, index, 4); }
  static V hardware_rcp(V x) { return _mm256_rcp_ps(x); }
  static V hardware_rsqrt(V x) { return _mm256_rsqrt_ps(x); }

  // For the triangle filters (simd/channels/smoothing/conv_tri_vector.h and the fused level
  // pass, simd/resample/resample_smooth_vector.h: both use these, so that the two filters round
  // every sum the same way). a + 2b in one fused multiply-add: 2b is exact (a power-of-two
  // scaling), so rounding a + 2b once is what the separate multiply and add give (unless 2b
  // overflows, |b| >= 2^127). Lane shifts take two instructions (vperm2f128 + vpalignr): the
  // row pass of radius >= 2 measured 8% slower with them than with unaligned loads.
  static V add_twice(V a, V b) { return _mm256_fmadd_ps(_mm256_set1_ps(2.0f), b, a); }
  template <int K>
  static V shift(V a, V b) {                                                      // lanes K .. K + 7 of a:b, 0 < K < 8
    const __m256i mid = _mm256_castps_si256(_mm256_permute2f128_ps(a, b, 0x21));  // lanes 4 .. 11
    if constexpr (K == 4) return _mm256_castsi256_ps(mid);
    if constexpr (K < 4) return _mm256_castsi256_ps(_mm256_alignr_epi8(mid, _mm256_castps_si256(a), 4 * K));
    if constexpr (K > 4) return _mm256_castsi256_ps(_mm256_alignr_epi8(_mm256_castps_si256(b), mid, 4 * (K - 4)));
  }
  static constexpr bool kCheapShifts = false;
  // For the fused level pass (simd/resample/resample_smooth_vector.h): lane permutes, and the
  // masked last vector of a row (the first n lanes, 1 <= n <= 8).
  using Index = __m256i;
  static Index indices(const std::int32_t* lanes) {
    return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(lanes));
  }
  static V permute(V v, Index i) { return _mm256_permutevar8x32_ps(v, i); }
  using Tail = __m256i;
  static Tail tail_lanes(int n) {
    return _mm256_cmpgt_epi32(_mm256_set1_epi32(n), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
  }
  static V load_tail(const float* p, Tail m) { return _mm256_maskload_ps(p, m); }
  static void store_tail(float* p, V v, Tail m) { _mm256_maskstore_ps(p, m, v); }

  // For the kernels specified to rounding only (simd/linalg/linalg_vector.h): acc + a * b
  // fused, and the sum of the lanes.
  static V mul_add(V acc, V a, V b) { return _mm256_fmadd_ps(a, b, acc); }
  static float reduce_add(V v) {
    __m128 h = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
    h = _mm_hadd_ps(h, h);
    h = _mm_hadd_ps(h, h);
    return _mm_cvtss_f32(h);
  }
};

}  // namespace
}  // namespace ubd::avx2
