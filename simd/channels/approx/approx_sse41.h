// SSE4.1 forms of the reference's approximate reciprocal and reciprocal square root
// (reference_rcp / reference_rsqrt of simd/channel_kernels.h), for the channel kernels.
//
// Why not plain _mm_rcp_ps / _mm_rsqrt_ps: their results are implementation-defined and
// differ between CPU vendors (and from the tables the golden outputs were made with). The
// reference results depend only on the top 12 mantissa bits (rsqrt: plus exponent parity)
// and scale exactly with the exponent, so a lookup in a table built once from
// reference_rcp / reference_rsqrt themselves, plus an exponent adjustment, gives the same
// bits for every normal input (SSE has no gather: four scalar loads). Lanes outside that
// fast path (zero, denormals, inf, NaN, negative rsqrt, results that would flush) go
// through the scalar functions.
//
// Where this CPU's rcpps / rsqrtps have been checked to give the table values (once, on
// first use: every mantissa at two exponents and a strided sample at every exponent of
// the fast path, see approx_tables_sse41.cpp), the instruction replaces the lookup.
#pragma once

#include <smmintrin.h>

#include <cstdint>

#include "simd/channel_kernels.h"

namespace ubd::sse41 {

// Result bits of reference_rcp(1 + k/4096), k in [0, 4096).
const std::int32_t* rcp_mantissa_table();
// Result bits of reference_rsqrt((1 + k/4096) * 2^p) at index p*4096 + k, p in {0, 1}.
const std::int32_t* rsqrt_mantissa_table();

struct Approx {
  const std::int32_t* rcp;
  const std::int32_t* rsqrt;
  bool hardware;
};
Approx approx_state();  // fetch once per kernel call

// table[index[i]] for the 4 lanes.
inline __m128i lookup4(const std::int32_t* table, __m128i index) {
  return _mm_setr_epi32(table[_mm_extract_epi32(index, 0)], table[_mm_extract_epi32(index, 1)],
                        table[_mm_extract_epi32(index, 2)], table[_mm_extract_epi32(index, 3)]);
}
inline __m128 lookup4(const float* table, __m128i index) {
  return _mm_setr_ps(table[_mm_extract_epi32(index, 0)], table[_mm_extract_epi32(index, 1)],
                     table[_mm_extract_epi32(index, 2)], table[_mm_extract_epi32(index, 3)]);
}

namespace detail {
inline __m128 scalar_lanes(__m128 x, float (*f)(float)) {
  alignas(16) float v[4];
  _mm_store_ps(v, x);
  for (float& e : v) e = f(e);
  return _mm_load_ps(v);
}
}  // namespace detail

inline __m128 reference_rcp4(__m128 x, const Approx& a) {
  const __m128i u = _mm_castps_si128(x);
  const __m128i e = _mm_and_si128(_mm_srli_epi32(u, 23), _mm_set1_epi32(0xff));
  // Fast path: exponent in [1, 252] (normal input, result neither infinite nor flushed).
  const __m128i bad = _mm_or_si128(_mm_cmpeq_epi32(e, _mm_setzero_si128()), _mm_cmpgt_epi32(e, _mm_set1_epi32(252)));
  if (!_mm_testz_si128(bad, bad)) return detail::scalar_lanes(x, reference_rcp);
  if (a.hardware) return _mm_rcp_ps(x);
  const __m128i k = _mm_and_si128(_mm_srli_epi32(u, 11), _mm_set1_epi32(0xfff));
  const __m128i t = lookup4(a.rcp, k);
  // The table result is for an input in [1, 2): lower its exponent by the input's.
  const __m128i shift = _mm_slli_epi32(_mm_sub_epi32(e, _mm_set1_epi32(127)), 23);
  const __m128i sign = _mm_and_si128(u, _mm_set1_epi32(static_cast<int>(0x80000000u)));
  return _mm_castsi128_ps(_mm_or_si128(_mm_sub_epi32(t, shift), sign));
}

inline __m128 reference_rsqrt4(__m128 x, const Approx& a) {
  const __m128i u = _mm_castps_si128(x);
  const __m128i e = _mm_and_si128(_mm_srli_epi32(u, 23), _mm_set1_epi32(0xff));
  const __m128i zero_or_denormal = _mm_cmpeq_epi32(e, _mm_setzero_si128());
  // Fast path: positive normal finite inputs, plus +-0 / denormals (-> +-inf, handled
  // below because flat image regions produce them all the time).
  const __m128i negative = _mm_cmpgt_epi32(_mm_setzero_si128(), u);
  const __m128i bad = _mm_or_si128(_mm_andnot_si128(zero_or_denormal, negative),
                                   _mm_cmpeq_epi32(e, _mm_set1_epi32(0xff)));
  if (!_mm_testz_si128(bad, bad)) return detail::scalar_lanes(x, reference_rsqrt);
  const __m128i inf = _mm_or_si128(_mm_set1_epi32(0x7f800000),
                                   _mm_and_si128(u, _mm_set1_epi32(static_cast<int>(0x80000000u))));
  if (a.hardware) return _mm_castsi128_ps(_mm_blendv_epi8(_mm_castps_si128(_mm_rsqrt_ps(x)), inf, zero_or_denormal));
  const __m128i unbiased = _mm_sub_epi32(e, _mm_set1_epi32(127));
  const __m128i parity = _mm_and_si128(unbiased, _mm_set1_epi32(1));
  const __m128i k = _mm_or_si128(_mm_slli_epi32(parity, 12),
                                 _mm_and_si128(_mm_srli_epi32(u, 11), _mm_set1_epi32(0xfff)));
  const __m128i t = lookup4(a.rsqrt, k);
  // (unbiased - parity) is even: halving it is exact (arithmetic shift keeps the sign).
  const __m128i half = _mm_srai_epi32(_mm_sub_epi32(unbiased, parity), 1);
  const __m128i r = _mm_sub_epi32(t, _mm_slli_epi32(half, 23));
  return _mm_castsi128_ps(_mm_blendv_epi8(r, inf, zero_or_denormal));
}

// reference_rcp for positive x whose exponent field is in [1, 252] (input and reciprocal
// normal: reference_rcp4's special-case test could never fire), e.g. the LUV denominator.
inline __m128 rcp_positive_normal4(__m128 x, const Approx& a) {
  if (a.hardware) return _mm_rcp_ps(x);
  const __m128i u = _mm_castps_si128(x);
  const __m128i t = lookup4(a.rcp, _mm_and_si128(_mm_srli_epi32(u, 11), _mm_set1_epi32(0xfff)));
  // The table result is for an input in [1, 2): lower its exponent by the input's.
  const __m128i shift = _mm_sub_epi32(_mm_and_si128(u, _mm_set1_epi32(0x7f800000)), _mm_set1_epi32(127 << 23));
  return _mm_castsi128_ps(_mm_sub_epi32(t, shift));
}

// The two as functors for the family templates (the state fetched once per kernel call).
struct ReferenceRcp {
  Approx approx = approx_state();
  __m128 operator()(__m128 x) const { return reference_rcp4(x, approx); }
};
struct ReferenceRcpPositiveNormal {
  Approx approx = approx_state();
  __m128 operator()(__m128 x) const { return rcp_positive_normal4(x, approx); }
};

}  // namespace ubd::sse41
