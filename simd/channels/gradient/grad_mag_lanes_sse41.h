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
#include "simd/channels/gradient/grad_mag_lanes_x86.h"
#include "simd/lanes/lanes_sse41.h"

namespace ubd::sse41 {
// Internal linkage: see simd/lanes/lanes_sse41.h.
namespace {

// The gradient schedule's operations beyond the lanes (simd/channels/gradient/grad_mag_vector.h).
struct GradMagLanes : grad_mag_x86::GradMagOps<approx_vector::Approximations<Lanes, approx_state>> {
  // maxps returns its second operand unless the first is strictly greater (also for a NaN):
  // the blend, in one instruction.
  static V keep_larger(V candidate, V best, M) { return _mm_max_ps(candidate, best); }
  static V previous_or_self(V v) { return _mm_shuffle_ps(v, v, _MM_SHUFFLE(2, 1, 0, 0)); }
  static V next_or_self(V v) { return _mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 3, 2, 1)); }
  // Correctly rounded (IEEE), so the same bits on every x86 CPU (portable arithmetic).
  static V sqrt(V x) { return _mm_sqrt_ps(x); }
};

}  // namespace
}  // namespace ubd::sse41
