// The AVX2 policy of the rcp/rsqrt emulation (simd/channels/approx/approx_vector.h, which says
// why the results are emulated): the lookups are 8-lane gathers; rcpps / rsqrtps replace them
// where this CPU's passed the check (approx_tables_avx2.cpp). That holds on the AMD CPU the
// tables were measured on; on a CPU that differs the check fails and the gather is used.
//
// Include simd/lanes/fp_contract_off.h first in every file that includes this one.
#pragma once

#include <immintrin.h>

#include <cstdint>

#include "simd/channels/approx/approx_vector.h"
#include "simd/lanes/lanes_avx2.h"

namespace ubd::avx2 {
// Internal linkage: see simd/lanes/lanes_sse41.h.
namespace {

struct ApproxLanes : Lanes {
  typedef std::int32_t Int32s __attribute__((vector_size(32)));
  typedef std::uint32_t Uint32s __attribute__((vector_size(32)));
  static Int32s bits(V x) { return (Int32s)_mm256_castps_si256(x); }
  static V floats(Int32s b) { return _mm256_castsi256_ps((__m256i)b); }
  static bool any(Int32s mask) { return !_mm256_testz_si256((__m256i)mask, (__m256i)mask); }
  static Int32s select_bits(Int32s mask, Int32s if_set, Int32s if_clear) {
    return (Int32s)_mm256_blendv_epi8((__m256i)if_clear, (__m256i)if_set, (__m256i)mask);
  }
  static Int32s lookup_bits(const std::int32_t* t, Int32s i) {
    return (Int32s)_mm256_i32gather_epi32(t, (__m256i)i, 4);
  }
  static constexpr bool kHardwareApprox = true;
  static V hardware_rcp(V x) { return _mm256_rcp_ps(x); }
  static V hardware_rsqrt(V x) { return _mm256_rsqrt_ps(x); }
  static ApproxState approx_state() { return avx2::approx_state(); }
};

using ReferenceRcp = approx_vector::ReferenceRcp<ApproxLanes>;
using ReferenceRcpPositiveNormal = approx_vector::ReferenceRcpPositiveNormal<ApproxLanes>;

}  // namespace
}  // namespace ubd::avx2
