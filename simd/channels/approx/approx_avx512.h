// The AVX-512 policy of the rcp/rsqrt emulation (simd/channels/approx/approx_vector.h, which
// says why the results are emulated), on the AVX2 state (simd/channels/approx/approx_state.h:
// the tables and the once-per-process check of this CPU's rcpps/rsqrtps).
//
// The hardware path is rcpps/rsqrtps on the two 256-bit halves (VEX encodings under
// AVX-512VL), not vrcp14ps/vrsqrt14ps: those are more accurate than the reference, so they
// give other bits. The table path is a 16-lane gather.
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

struct ApproxLanes : Lanes {
  typedef std::int32_t Int32s __attribute__((vector_size(64)));
  typedef std::uint32_t Uint32s __attribute__((vector_size(64)));
  static Int32s bits(V x) { return (Int32s)_mm512_castps_si512(x); }
  static V floats(Int32s b) { return _mm512_castsi512_ps((__m512i)b); }
  static bool any(Int32s mask) { return _mm512_movepi32_mask((__m512i)mask) != 0; }
  static Int32s select_bits(Int32s mask, Int32s if_set, Int32s if_clear) {
    return (Int32s)_mm512_mask_blend_epi32(_mm512_movepi32_mask((__m512i)mask), (__m512i)if_clear, (__m512i)if_set);
  }
  static Int32s lookup_bits(const std::int32_t* t, Int32s i) {
    return (Int32s)_mm512_i32gather_epi32((__m512i)i, t, 4);
  }
  static constexpr bool kHardwareApprox = true;
  static V hardware_rcp(V x) { return on_halves<_mm256_rcp_ps>(x); }
  static V hardware_rsqrt(V x) { return on_halves<_mm256_rsqrt_ps>(x); }
  static ApproxState approx_state() { return avx2::approx_state(); }

 private:
  template <__m256 (*kOp)(__m256)>
  static V on_halves(V x) {
    const __m256 low = kOp(_mm512_castps512_ps256(x));
    const __m256 high = kOp(_mm512_extractf32x8_ps(x, 1));
    return _mm512_insertf32x8(_mm512_castps256_ps512(low), high, 1);
  }
};

using ReferenceRcp = approx_vector::ReferenceRcp<ApproxLanes>;
using ReferenceRcpPositiveNormal = approx_vector::ReferenceRcpPositiveNormal<ApproxLanes>;

}  // namespace
}  // namespace ubd::avx512
