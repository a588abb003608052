// 16-lane forms of the reference's approximate reciprocal and reciprocal square root
// (reference_rcp / reference_rsqrt of simd/channel_kernels.h) for the AVX-512 channel
// kernels: the same two paths as the AVX2 forms (simd/channels/approx/approx_avx2.h, which says
// why the results are emulated), on the same state (simd/channels/approx/approx_state_x86.h:
// the tables and the once-per-process check of this CPU's rcpps/rsqrtps).
//
// The hardware path is rcpps/rsqrtps on the two 256-bit halves (VEX encodings under
// AVX-512VL), not vrcp14ps/vrsqrt14ps: those are more accurate than the reference, so they
// give other bits. The table path is a 16-lane gather. Lanes outside the fast path (zero,
// denormal, inf, NaN, negative rsqrt, results that would flush) go through the scalar
// functions, so every input gives exactly the scalar result.
//
// Internal linkage throughout: a copy of these functions built with AVX-512 flags must
// never be one the linker could pick for another ISA's caller (that is why this file does
// not include the AVX2 header, whose inline functions have external linkage).
#pragma once

#include <cstdint>

#include "simd/channels/approx/approx_state_x86.h"
#include "simd/lanes/intrinsics_avx512.h"
#include "simd/channel_kernels.h"

namespace ubd::avx512 {
namespace {

using avx2::Approx;
using avx2::approx_state;

inline __m512 scalar_lanes16(__m512 x, float (*f)(float)) {
  alignas(64) float v[16];
  _mm512_store_ps(v, x);
  for (float& e : v) e = f(e);
  return _mm512_load_ps(v);
}

// rcpps / rsqrtps on each 256-bit half (valid only where a.hardware says they agree).
inline __m512 rcpps16(__m512 x) {
  const __m256 low = _mm256_rcp_ps(_mm512_castps512_ps256(x));
  const __m256 high = _mm256_rcp_ps(_mm512_extractf32x8_ps(x, 1));
  return _mm512_insertf32x8(_mm512_castps256_ps512(low), high, 1);
}
inline __m512 rsqrtps16(__m512 x) {
  const __m256 low = _mm256_rsqrt_ps(_mm512_castps512_ps256(x));
  const __m256 high = _mm256_rsqrt_ps(_mm512_extractf32x8_ps(x, 1));
  return _mm512_insertf32x8(_mm512_castps256_ps512(low), high, 1);
}

inline __m512i exponent_field(__m512i u) { return _mm512_and_si512(_mm512_srli_epi32(u, 23), _mm512_set1_epi32(0xff)); }
inline __m512i mantissa_index(__m512i u) {
  return _mm512_and_si512(_mm512_srli_epi32(u, 11), _mm512_set1_epi32(0xfff));
}

// reference_rcp for positive x whose exponent field is in [1, 252] (no special case, no sign).
inline __m512 rcp_positive_normal16(__m512 x, const Approx& a) {
  if (a.hardware) return rcpps16(x);
  const __m512i u = _mm512_castps_si512(x);
  const __m512i t = _mm512_i32gather_epi32(mantissa_index(u), a.rcp, 4);
  // The table result is for an input in [1, 2): lower its exponent by the input's.
  const __m512i shift = _mm512_sub_epi32(_mm512_and_si512(u, _mm512_set1_epi32(0x7f800000)),
                                         _mm512_set1_epi32(127 << 23));
  return _mm512_castsi512_ps(_mm512_sub_epi32(t, shift));
}

// reference_rsqrt for positive normal finite x (no special case).
inline __m512 rsqrt_positive_normal16(__m512 x, const Approx& a) {
  if (a.hardware) return rsqrtps16(x);
  const __m512i u = _mm512_castps_si512(x);
  const __m512i unbiased = _mm512_sub_epi32(_mm512_srli_epi32(u, 23), _mm512_set1_epi32(127));
  const __m512i parity = _mm512_and_si512(unbiased, _mm512_set1_epi32(1));
  const __m512i k = _mm512_or_si512(_mm512_slli_epi32(parity, 12), mantissa_index(u));
  const __m512i t = _mm512_i32gather_epi32(k, a.rsqrt, 4);
  // (unbiased - parity) is even: halving it is exact (arithmetic shift keeps the sign).
  const __m512i half = _mm512_srai_epi32(_mm512_sub_epi32(unbiased, parity), 1);
  return _mm512_castsi512_ps(_mm512_sub_epi32(t, _mm512_slli_epi32(half, 23)));
}

// reference_rcp for every input.
inline __m512 reference_rcp16(__m512 x, const Approx& a) {
  const __m512i u = _mm512_castps_si512(x);
  // Fast path: exponent in [1, 252] (normal input, result neither infinite nor flushed).
  const __mmask16 special = _mm512_cmpge_epu32_mask(_mm512_sub_epi32(exponent_field(u), _mm512_set1_epi32(1)),
                                                    _mm512_set1_epi32(252));
  if (special != 0) return scalar_lanes16(x, reference_rcp);
  if (a.hardware) return rcpps16(x);
  const __m512i sign = _mm512_and_si512(u, _mm512_set1_epi32(static_cast<int>(0x80000000u)));
  const __m512 magnitude = _mm512_castsi512_ps(_mm512_xor_si512(u, sign));
  return _mm512_castsi512_ps(_mm512_or_si512(_mm512_castps_si512(rcp_positive_normal16(magnitude, a)), sign));
}

// reference_rsqrt for every input.
inline __m512 reference_rsqrt16(__m512 x, const Approx& a) {
  const __m512i u = _mm512_castps_si512(x);
  const __m512i e = exponent_field(u);
  const __mmask16 zero_or_denormal = _mm512_cmpeq_epi32_mask(e, _mm512_setzero_si512());
  // Fast path: positive normal finite inputs, plus +-0 / denormals (-> +-inf, handled
  // below because flat image regions produce them all the time).
  const __mmask16 negative = _mm512_cmplt_epi32_mask(u, _mm512_setzero_si512());
  const __mmask16 special = (negative & ~zero_or_denormal) | _mm512_cmpeq_epi32_mask(e, _mm512_set1_epi32(0xff));
  if (special != 0) return scalar_lanes16(x, reference_rsqrt);
  const __m512i inf = _mm512_or_si512(_mm512_set1_epi32(0x7f800000),
                                      _mm512_and_si512(u, _mm512_set1_epi32(static_cast<int>(0x80000000u))));
  const __m512 r = rsqrt_positive_normal16(x, a);
  return _mm512_mask_blend_ps(zero_or_denormal, r, _mm512_castsi512_ps(inf));
}

}  // namespace
// The two as functors for the family templates (the state fetched once per kernel call).
struct ReferenceRcp {
  Approx approx = approx_state();
  __m512 operator()(__m512 x) const { return reference_rcp16(x, approx); }
};
struct ReferenceRcpPositiveNormal {
  Approx approx = approx_state();
  __m512 operator()(__m512 x) const { return rcp_positive_normal16(x, approx); }
};

}  // namespace ubd::avx512
