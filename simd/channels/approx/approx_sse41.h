// The SSE4.1 policy of the rcp/rsqrt emulation (simd/channels/approx/approx_vector.h, which says
// why the results are emulated): SSE has no gather, so a lookup is four scalar loads; rcpps /
// rsqrtps replace it where this CPU's passed the check (approx_tables_sse41.cpp).
//
// Include simd/lanes/fp_contract_off.h first in every file that includes this one.
#pragma once

#include <smmintrin.h>

#include <cstdint>

#include "simd/channels/approx/approx_vector.h"
#include "simd/lanes/lanes_sse41.h"

namespace ubd::sse41 {
// Internal linkage: see simd/lanes/lanes_sse41.h.
namespace {

struct ApproxLanes : Lanes {
  typedef std::int32_t Int32s __attribute__((vector_size(16)));
  typedef std::uint32_t Uint32s __attribute__((vector_size(16)));
  static Int32s bits(V x) { return (Int32s)_mm_castps_si128(x); }
  static V floats(Int32s b) { return _mm_castsi128_ps((__m128i)b); }
  static bool any(Int32s mask) { return !_mm_testz_si128((__m128i)mask, (__m128i)mask); }
  static Int32s select_bits(Int32s mask, Int32s if_set, Int32s if_clear) {
    return (Int32s)_mm_blendv_epi8((__m128i)if_clear, (__m128i)if_set, (__m128i)mask);
  }
  static Int32s lookup_bits(const std::int32_t* t, Int32s i) { return Int32s{t[i[0]], t[i[1]], t[i[2]], t[i[3]]}; }
  static constexpr bool kHardwareApprox = true;
  static V hardware_rcp(V x) { return _mm_rcp_ps(x); }
  static V hardware_rsqrt(V x) { return _mm_rsqrt_ps(x); }
  static ApproxState approx_state() { return sse41::approx_state(); }
};

using ReferenceRcp = approx_vector::ReferenceRcp<ApproxLanes>;
using ReferenceRcpPositiveNormal = approx_vector::ReferenceRcpPositiveNormal<ApproxLanes>;

}  // namespace
}  // namespace ubd::sse41
