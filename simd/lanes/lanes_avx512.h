// The AVX-512 lanes: 16 floats (or int32) per vector and the operations the family
// templates (simd/channels/*/*_vector.h) are written in; see simd/lanes/lanes_sse41.h for
// the contract. Rows end in one masked vector (kMaskedTail): masked loads read nothing past
// the row and masked stores write nothing past it.
//
// Include simd/lanes/fp_contract_off.h first in every file that includes this one.
#pragma once

#include <cstdint>

#include "simd/lanes/intrinsics_avx512.h"

namespace ubd::avx512 {
// Internal linkage: see simd/lanes/lanes_sse41.h.
namespace {

struct Lanes {
  using V = __m512;
  using I = __m512i;
  static constexpr int kLanes = 16;
  static constexpr bool kMaskedTail = true;

  static __mmask16 first_lanes(int n) { return static_cast<__mmask16>((1u << n) - 1); }  // n in [0, 16)

  static V load(const float* p) { return _mm512_loadu_ps(p); }
  static void store(float* p, V v) { _mm512_storeu_ps(p, v); }
  // The first n (0..15) floats at p; the other lanes are 0.
  static V load_first(const float* p, int n) { return _mm512_maskz_loadu_ps(first_lanes(n), p); }
  static void store_first(float* p, V v, int n) { _mm512_mask_storeu_ps(p, first_lanes(n), v); }
  static V splat(float f) { return _mm512_set1_ps(f); }
  static V zero() { return _mm512_setzero_ps(); }
  static V add(V a, V b) { return _mm512_add_ps(a, b); }
  static V sub(V a, V b) { return _mm512_sub_ps(a, b); }
  static V mul(V a, V b) { return _mm512_mul_ps(a, b); }
  static V div(V a, V b) { return _mm512_div_ps(a, b); }
  static I splat_int(int v) { return _mm512_set1_epi32(v); }
  // vcvttps2dq gives 0x80000000 for NaN and out-of-range lanes, as the AVX2 and scalar x86 forms.
  static I truncate(V v) { return _mm512_cvttps_epi32(v); }
  static V to_float(I v) { return _mm512_cvtepi32_ps(v); }

  static I or_where_greater_equal(I pattern, V a, V b, int bit) {
    const __mmask16 set = _mm512_cmp_ps_mask(a, b, _CMP_GE_OQ);
    return _mm512_mask_or_epi32(pattern, set, pattern, _mm512_set1_epi32(bit));
  }
  static V lookup(const float* table, I index) { return _mm512_i32gather_ps(index, table, 4); }

  // 16 consecutive 4-float cells as 4 vectors "float j of each cell": out[j] lane c =
  // p[4c + j] (lanes 0-7 from p[0..31], 8-15 from p[32..63]); see simd/lanes/lanes_sse41.h.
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
  // out[j] lane c = table[index[4c + j]] (plain loads: a gather was slower on the CPUs measured).
  static void lookup_cells_transposed(const std::int32_t* i, const float* t, V out[4]) {
    for (int j = 0; j < 4; ++j)
      out[j] = _mm512_setr_ps(t[i[j]], t[i[4 + j]], t[i[8 + j]], t[i[12 + j]], t[i[16 + j]], t[i[20 + j]], t[i[24 + j]],
                              t[i[28 + j]], t[i[32 + j]], t[i[36 + j]], t[i[40 + j]], t[i[44 + j]], t[i[48 + j]],
                              t[i[52 + j]], t[i[56 + j]], t[i[60 + j]]);
  }

  // The cells of load_cells_transposed in the order of an in-lane 4 x 4 transpose (the block
  // sums, simd/channels/aggregate/aggregate_vector.h): element 4L + i of out[j] is float j of
  // cell 4i + L (128-bit lane L of load k holds cell 4k + L). In-lane shuffles only (8 per 16
  // cells, against 8 two-source cross-lane permutes for the natural order); sums are per
  // lane, so one permute per output vector restores the order (cells_in_order).
  static void load_cells(const float* p, V out[4]) { load_cells_lane_transposed<true>(p, 16, out); }
  // The first `cells` (1..16) cells; floats past them are not read and count as 0.
  static void load_first_cells(const float* p, int cells, V out[4]) {
    load_cells_lane_transposed<false>(p, cells, out);
  }
  static V cells_in_order(V v) {
    return _mm512_permutexvar_ps(_mm512_setr_epi32(0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15), v);
  }
  template <bool kAllCells>
  static void load_cells_lane_transposed(const float* p, int cells, V out[4]) {
    V a[4];
    for (int k = 0; k < 4; ++k) {
      const int floats = kAllCells ? 16 : cells * 4 - 16 * k;
      a[k] = floats >= 16 ? load(p + 16 * k) : floats <= 0 ? zero() : load_first(p + 16 * k, floats);
    }
    const V t0 = _mm512_unpacklo_ps(a[0], a[1]), t1 = _mm512_unpackhi_ps(a[0], a[1]);
    const V t2 = _mm512_unpacklo_ps(a[2], a[3]), t3 = _mm512_unpackhi_ps(a[2], a[3]);
    out[0] = _mm512_castpd_ps(_mm512_unpacklo_pd(_mm512_castps_pd(t0), _mm512_castps_pd(t2)));
    out[1] = _mm512_castpd_ps(_mm512_unpackhi_pd(_mm512_castps_pd(t0), _mm512_castps_pd(t2)));
    out[2] = _mm512_castpd_ps(_mm512_unpacklo_pd(_mm512_castps_pd(t1), _mm512_castps_pd(t3)));
    out[3] = _mm512_castpd_ps(_mm512_unpackhi_pd(_mm512_castps_pd(t1), _mm512_castps_pd(t3)));
  }

  // Lane masks and selections (the orientation histograms); see simd/lanes/lanes_sse41.h.
  using M = __mmask16;
  static I zero_above(I b, I last) { return _mm512_maskz_mov_epi32(_mm512_cmple_epi32_mask(b, last), b); }
  static M equal(I a, I b) { return _mm512_cmpeq_epi32_mask(a, b); }
  static V bin_value(M in0, V m0, M in1, V m1) { return _mm512_mask_blend_ps(in0, _mm512_maskz_mov_ps(in1, m1), m0); }
  // Comparisons and selection; see simd/lanes/lanes_sse41.h. vminps returns its second operand
  // when either is NaN: non-NaN for a constant clamp.
  static V min(V a, V b) { return _mm512_min_ps(a, b); }
  static M less(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_LT_OQ); }
  static M greater(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_GT_OQ); }
  static M above(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_NLE_UQ); }
  static V select(M m, V if_set, V if_clear) { return _mm512_mask_blend_ps(m, if_clear, if_set); }
  static M both(M a, M b) { return _kand_mask16(a, b); }

  // For the triangle filters; see simd/lanes/lanes_avx2.h (a lane shift is one valignd here).
  static V add_twice(V a, V b) { return _mm512_fmadd_ps(_mm512_set1_ps(2.0f), b, a); }
  template <int K>
  static V shift(V a, V b) {  // lanes K .. K + 15 of a:b, 0 < K < 16
    return _mm512_castsi512_ps(_mm512_alignr_epi32(_mm512_castps_si512(b), _mm512_castps_si512(a), K));
  }
  static constexpr bool kCheapShifts = true;
  // For the fused level pass; see simd/lanes/lanes_avx2.h (here 1 <= n <= 16).
  using Index = __m512i;
  static Index indices(const std::int32_t* lanes) { return _mm512_loadu_si512(lanes); }
  static V permute(V v, Index i) { return _mm512_permutexvar_ps(i, v); }
  using Tail = __mmask16;
  static Tail tail_lanes(int n) { return static_cast<Tail>((1u << n) - 1); }
  static V load_tail(const float* p, Tail m) { return _mm512_maskz_loadu_ps(m, p); }
  static void store_tail(float* p, V v, Tail m) { _mm512_mask_storeu_ps(p, m, v); }

  // For the rcp/rsqrt emulation (simd/channels/approx/approx_vector.h); see simd/lanes/lanes_sse41.h.
  // The instructions are rcpps/rsqrtps on the two 256-bit halves (VEX encodings under
  // AVX-512VL), not vrcp14ps/vrsqrt14ps: those are more accurate than the reference, so they
  // give other bits.
  static bool any(I mask) { return _mm512_movepi32_mask(mask) != 0; }
  static I gather_int(const std::int32_t* table, I index) { return _mm512_i32gather_epi32(index, table, 4); }
  static V hardware_rcp(V x) { return on_halves<_mm256_rcp_ps>(x); }
  static V hardware_rsqrt(V x) { return on_halves<_mm256_rsqrt_ps>(x); }
  template <__m256 (*kOp)(__m256)>
  static V on_halves(V x) {
    const __m256 low = kOp(_mm512_castps512_ps256(x));
    return _mm512_insertf32x8(_mm512_castps256_ps512(low), kOp(_mm512_extractf32x8_ps(x, 1)), 1);
  }
};

// A 256-entry float table (the LBP pattern values) held in 16 registers and looked up by
// permutes instead of a gather (a gather was most of the AVX2 LBP kernel's time): vpermt2ps
// picks from 32 entries by the index's low 5 bits, and bits 5, 6, 7 choose among the eight
// results by masked blends.
struct Table256InRegisters {
  __m512 part[16];
  explicit Table256InRegisters(const float* values) {
    for (int i = 0; i < 16; ++i) part[i] = _mm512_loadu_ps(values + i * 16);
  }
  // table[index] per lane, index in [0, 256).
  __m512 lookup(__m512i index) const {
    __m512 by_low5[8];
    for (int i = 0; i < 8; ++i) by_low5[i] = _mm512_permutex2var_ps(part[2 * i], index, part[2 * i + 1]);
    const __mmask16 bit5 = _mm512_test_epi32_mask(index, _mm512_set1_epi32(1 << 5));
    const __mmask16 bit6 = _mm512_test_epi32_mask(index, _mm512_set1_epi32(1 << 6));
    const __mmask16 bit7 = _mm512_test_epi32_mask(index, _mm512_set1_epi32(1 << 7));
    __m512 by_low6[4], by_low7[2];
    for (int i = 0; i < 4; ++i) by_low6[i] = _mm512_mask_blend_ps(bit5, by_low5[2 * i], by_low5[2 * i + 1]);
    for (int i = 0; i < 2; ++i) by_low7[i] = _mm512_mask_blend_ps(bit6, by_low6[2 * i], by_low6[2 * i + 1]);
    return _mm512_mask_blend_ps(bit7, by_low7[0], by_low7[1]);
  }
};

}  // namespace
}  // namespace ubd::avx512
