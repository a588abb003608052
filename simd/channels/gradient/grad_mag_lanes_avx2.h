// The AVX2 operations of the gradient magnitude and orientation schedule
// (simd/channels/gradient/grad_mag_vector.h: 8 pixels of a row at a time, bit-exact with
// simd/channels/gradient/grad_mag_scalar.cpp), bound in the AVX2 channel tables
// (simd/channels/table/channel_table_avx2.cpp). rsqrt/rcp are rsqrtps/rcpps where this CPU's were checked to give the
// reference table values, else table gathers (simd/channels/approx/approx_vector.h).
//
// Include simd/lanes/fp_contract_off.h first in every file that includes this one.
#pragma once

#include <cstdint>
#include <immintrin.h>

#include "simd/channels/approx/approx_vector.h"
#include "simd/channels/gradient/grad_mag_lanes_x86.h"
#include "simd/lanes/lanes_avx2.h"

namespace ubd::avx2 {
// Internal linkage: see simd/lanes/lanes_sse41.h.
namespace {

// The gradient schedule's operations beyond the lanes (simd/channels/gradient/grad_mag_vector.h).
struct GradMagLanes : grad_mag_x86::GradMagOps<approx_vector::Approximations<Lanes, approx_state>> {
  // maxps returns its second operand unless the first is strictly greater (also for a NaN):
  // the blend, in one instruction that is cheaper than blendv on Intel cores.
  static V keep_larger(V candidate, V best, M) { return _mm256_max_ps(candidate, best); }
  static V previous_or_self(V v) { return _mm256_permutevar8x32_ps(v, _mm256_setr_epi32(0, 0, 1, 2, 3, 4, 5, 6)); }
  static V next_or_self(V v) { return _mm256_permutevar8x32_ps(v, _mm256_setr_epi32(1, 2, 3, 4, 5, 6, 7, 7)); }
  // Correctly rounded (IEEE), so the same bits on every x86 CPU (portable arithmetic).
  static V sqrt(V x) { return _mm256_sqrt_ps(x); }
};

}  // namespace
}  // namespace ubd::avx2
