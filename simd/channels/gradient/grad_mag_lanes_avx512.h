// The AVX-512 operations of the gradient magnitude and orientation schedule
// (simd/channels/gradient/grad_mag_vector.h: 16 pixels of a row at a time, bit-exact with
// simd/channels/gradient/grad_mag_scalar.cpp), bound in the AVX-512 channel tables
// (simd/channels/table/channel_table_avx512.cpp). opmask registers for the lane selections; rsqrt/rcp are rsqrtps/rcpps
// where this CPU's were checked to give the reference table values, else table gathers
// (simd/channels/approx/approx_vector.h).
//
// Include simd/lanes/fp_contract_off.h first in every file that includes this one.
#pragma once

#include <cstdint>

#include "simd/channels/approx/approx_vector.h"
#include "simd/lanes/intrinsics_avx512.h"
#include "simd/lanes/lanes_avx512.h"

namespace ubd::avx512 {
// Internal linkage: see simd/lanes/lanes_sse41.h.
namespace {

// The gradient schedule's operations beyond the lanes (simd/channels/gradient/grad_mag_vector.h).
struct GradMagLanes : approx_vector::Approximations<Lanes, avx2::approx_state> {
  static void store_index(std::int32_t* p, I v) { _mm512_storeu_si512(p, v); }
  static V keep_larger(V candidate, V best, M wins) { return _mm512_mask_mov_ps(best, wins, candidate); }
  static V previous_or_self(V v) {
    return _mm512_permutexvar_ps(_mm512_setr_epi32(0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14), v);
  }
  static V next_or_self(V v) {
    return _mm512_permutexvar_ps(_mm512_setr_epi32(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 15), v);
  }
  static V xor_sign_of(V v, V s) {
    return _mm512_castsi512_ps(_mm512_ternarylogic_epi32(_mm512_castps_si512(v), _mm512_castps_si512(s),
                                                         _mm512_set1_epi32(static_cast<int>(0x80000000u)), 0x78));
  }
  static I clamp(I v, int lo, int hi) {
    return _mm512_min_epi32(_mm512_max_epi32(v, _mm512_set1_epi32(lo)), _mm512_set1_epi32(hi));
  }
  static bool any_inf_or_nan(V m2) {
    return _mm512_cmpge_epu32_mask(_mm512_castps_si512(m2), _mm512_set1_epi32(0x7f800000)) != 0;
  }
  static M below_smallest_normal(V m2) {
    return _mm512_cmplt_epi32_mask(_mm512_castps_si512(m2), _mm512_set1_epi32(0x00800000));
  }
  // Correctly rounded (IEEE), so the same bits on every x86 CPU (portable arithmetic).
  static V sqrt(V x) { return _mm512_sqrt_ps(x); }
};

}  // namespace
}  // namespace ubd::avx512
