// The SSE4.1 lanes: 4 floats (or int32) per vector and the operations the family templates
// (simd/channels/*/*_vector.h) are written in. A family that needs more (shifts, transposes
// of its own, fused steps) derives its policy from this one in its _sse41.cpp file.
//
// Include simd/lanes/fp_contract_off.h first in every file that includes this one.
#pragma once

#include <smmintrin.h>

#include <cstdint>

namespace ubd::sse41 {
// Internal linkage: each ISA's file compiles its own copy with its own instruction set
// flags (an inline function shared between them could be linked in its AVX2 build).
namespace {

struct Lanes {
  using V = __m128;   // floats
  using I = __m128i;  // int32
  static constexpr int kLanes = 4;
  // Whether a row's last partial vector is computed by masked loads and stores
  // (load_first / store_first); else the family's scalar span finishes the row.
  static constexpr bool kMaskedTail = false;

  static V load(const float* p) { return _mm_loadu_ps(p); }
  static void store(float* p, V v) { _mm_storeu_ps(p, v); }
  static V splat(float f) { return _mm_set1_ps(f); }
  static V zero() { return _mm_setzero_ps(); }
  static V add(V a, V b) { return _mm_add_ps(a, b); }
  static V sub(V a, V b) { return _mm_sub_ps(a, b); }
  static V mul(V a, V b) { return _mm_mul_ps(a, b); }
  static V div(V a, V b) { return _mm_div_ps(a, b); }
  static I splat_int(int v) { return _mm_set1_epi32(v); }
  static I truncate(V v) { return _mm_cvttps_epi32(v); }
  static V to_float(I v) { return _mm_cvtepi32_ps(v); }

  // pattern | (a >= b ? bit : 0) per lane (false for NaN, as the scalar comparison).
  static I or_where_greater_equal(I pattern, V a, V b, int bit) {
    return _mm_or_si128(pattern, _mm_and_si128(_mm_castps_si128(_mm_cmpge_ps(a, b)), _mm_set1_epi32(bit)));
  }
  // table[index] per lane (SSE has no gather: four scalar loads).
  static V lookup(const float* table, I index) {
    return _mm_setr_ps(table[_mm_extract_epi32(index, 0)], table[_mm_extract_epi32(index, 1)],
                       table[_mm_extract_epi32(index, 2)], table[_mm_extract_epi32(index, 3)]);
  }

  // 4 consecutive 4-float cells as 4 vectors "float j of each cell": out[j] lane c =
  // p[4c + j]. One cell per lane lets the 4 x 4 reductions (aggregate, grad_hist) add each
  // cell's floats in the scalar order, which a horizontal reduction would not.
  static void load_cells_transposed(const float* p, V out[4]) {
    __m128 r0 = _mm_loadu_ps(p), r1 = _mm_loadu_ps(p + 4), r2 = _mm_loadu_ps(p + 8), r3 = _mm_loadu_ps(p + 12);
    _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
    out[0] = r0;
    out[1] = r1;
    out[2] = r2;
    out[3] = r3;
  }
  // The same layout of looked-up values: out[j] lane c = table[index[4c + j]].
  static void lookup_cells_transposed(const std::int32_t* i, const float* t, V out[4]) {
    for (int j = 0; j < 4; ++j) out[j] = _mm_setr_ps(t[i[j]], t[i[4 + j]], t[i[8 + j]], t[i[12 + j]]);
  }

  // The cells of load_cells_transposed in whatever lane order cells_in_order() undoes (the
  // block sums, simd/channels/aggregate/aggregate_vector.h): here the natural order.
  static void load_cells(const float* p, V out[4]) { load_cells_transposed(p, out); }
  static V cells_in_order(V v) { return v; }

  // Lane masks and selections (the orientation histograms).
  using M = __m128;
  static I zero_above(I b, I last) { return _mm_andnot_si128(_mm_cmpgt_epi32(b, last), b); }  // b > last ? 0 : b
  static M equal(I a, I b) { return _mm_castsi128_ps(_mm_cmpeq_epi32(a, b)); }
  // m0 where in0, else m1 where in1, else +0.
  static V bin_value(M in0, V m0, M in1, V m1) { return _mm_blendv_ps(_mm_and_ps(in1, m1), m0, in0); }
  // Comparisons and selection of the gradient and cascade schedules: less is false with a NaN,
  // above (!(a <= b)) true with one; select takes if_set where m is set.
  static V min(V a, V b) { return _mm_min_ps(a, b); }
  static M less(V a, V b) { return _mm_cmplt_ps(a, b); }
  static M greater(V a, V b) { return _mm_cmpgt_ps(a, b); }
  static M above(V a, V b) { return _mm_cmpnle_ps(a, b); }
  static V select(M m, V if_set, V if_clear) { return _mm_blendv_ps(if_clear, if_set, m); }
  static M both(M a, M b) { return _mm_and_ps(a, b); }

  // For the rcp/rsqrt emulation (simd/channels/approx/approx_vector.h): whether any lane of an
  // int32 comparison mask is set, and the ISA's approximate instructions.
  static bool any(I mask) { return !_mm_testz_si128(mask, mask); }
  static V hardware_rcp(V x) { return _mm_rcp_ps(x); }
  static V hardware_rsqrt(V x) { return _mm_rsqrt_ps(x); }

  // For the kernels specified to rounding only (simd/linalg/linalg_vector.h): acc + a * b
  // (fused where the ISA has FMA), and the sum of the lanes.
  static V mul_add(V acc, V a, V b) { return _mm_add_ps(acc, _mm_mul_ps(a, b)); }
  static float reduce_add(V v) {
    v = _mm_hadd_ps(v, v);
    v = _mm_hadd_ps(v, v);
    return _mm_cvtss_f32(v);
  }
};

}  // namespace
}  // namespace ubd::sse41
