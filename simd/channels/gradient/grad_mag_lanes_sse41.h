// The SSE4.1 operations of the gradient magnitude and orientation schedule
// (simd/channels/gradient/grad_mag_vector.h: 4 pixels of a row at a time, bit-exact with
// simd/channels/gradient/grad_mag_scalar.cpp), bound in the SSE4.1 channel tables
// (simd/channels/table/channel_table_sse41.cpp). rsqrt/rcp are rsqrtps/rcpps where this CPU's were checked to give the
// reference table values, else four table loads (simd/channels/approx/approx_vector.h; SSE has no gather).
//
// Include simd/lanes/fp_contract_off.h first in every file that includes this one.
#pragma once

#include <cstdint>
#include <smmintrin.h>

#include "simd/channels/approx/approx_vector.h"
#include "simd/lanes/lanes_sse41.h"

namespace ubd::sse41 {
// Internal linkage: see simd/lanes/lanes_sse41.h.
namespace {

// The gradient schedule's operations beyond the lanes (simd/channels/gradient/grad_mag_vector.h).
struct GradMagLanes : approx_vector::Approximations<Lanes, approx_state> {
  static void store_index(std::int32_t* p, I v) { _mm_storeu_si128(reinterpret_cast<__m128i*>(p), v); }
  // maxps returns its second operand unless the first is strictly greater (also for a NaN):
  // the blend, in one instruction.
  static V keep_larger(V candidate, V best, M) { return _mm_max_ps(candidate, best); }
  static V previous_or_self(V v) { return _mm_shuffle_ps(v, v, _MM_SHUFFLE(2, 1, 0, 0)); }
  static V next_or_self(V v) { return _mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 3, 2, 1)); }
  static V xor_sign_of(V v, V s) {
    return _mm_xor_ps(v, _mm_and_ps(s, _mm_castsi128_ps(_mm_set1_epi32(static_cast<int>(0x80000000u)))));
  }
  static I clamp(I v, int lo, int hi) {
    return _mm_min_epi32(_mm_max_epi32(v, _mm_set1_epi32(lo)), _mm_set1_epi32(hi));
  }
  static bool any_inf_or_nan(V m2) {
    const __m128i u = _mm_castps_si128(m2);
    const __m128i special = _mm_cmpeq_epi32(_mm_max_epu32(u, _mm_set1_epi32(0x7f800000)), u);
    return !_mm_testz_si128(special, special);
  }
  static M below_smallest_normal(V m2) {
    return _mm_castsi128_ps(_mm_cmpgt_epi32(_mm_set1_epi32(0x00800000), _mm_castps_si128(m2)));
  }
  // Correctly rounded (IEEE), so the same bits on every x86 CPU (portable arithmetic).
  static V sqrt(V x) { return _mm_sqrt_ps(x); }
};

}  // namespace
}  // namespace ubd::sse41
