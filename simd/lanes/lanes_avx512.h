// The AVX-512 lanes: 16 floats (or int32) per vector and the operations the family
// templates (simd/channels/*/*_vector.h) are written in; see simd/lanes/lanes_sse41.h for
// the contract. Rows end in one masked vector (kMaskedTail): masked loads read nothing past
// the row and masked stores write nothing past it.
//
// Include simd/lanes/fp_contract_off_avx2.h first in every file that includes this one.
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
      out[j] = _mm512_setr_ps(t[i[j]], t[i[4 + j]], t[i[8 + j]], t[i[12 + j]], t[i[16 + j]], t[i[20 + j]],
                              t[i[24 + j]], t[i[28 + j]], t[i[32 + j]], t[i[36 + j]], t[i[40 + j]], t[i[44 + j]],
                              t[i[48 + j]], t[i[52 + j]], t[i[56 + j]], t[i[60 + j]]);
  }
};

}  // namespace
}  // namespace ubd::avx512
