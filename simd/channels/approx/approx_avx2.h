// AVX2 forms of the reference's approximate reciprocal and reciprocal square root
// (reference_rcp / reference_rsqrt of simd/channel_kernels.h), for the channel kernels.
//
// Why not _mm256_rcp_ps / _mm256_rsqrt_ps: their results are implementation-defined and
// differ between CPU vendors (and from the tables the golden outputs were made with). The
// reference results depend only on the top 12 mantissa bits (rsqrt: plus exponent parity)
// and scale exactly with the exponent, so a gather from a table built once from
// reference_rcp / reference_rsqrt themselves, plus an exponent adjustment, gives the
// same bits for every normal input. Lanes outside the fast path (zero, denormals, inf,
// NaN, negative rsqrt, results that would flush) go through the scalar functions, so every
// input gives exactly the scalar result.
//
// Where this CPU's rcpps / rsqrtps have been checked to give the table values (once, on
// first use: every mantissa at two exponents and a strided sample at every exponent of
// the fast path, see approx_tables_avx2.cpp), the fast path uses the instruction
// instead of the gather. That holds on the AMD CPU the tables were measured on; on a CPU
// that differs the check fails and the gather is used.
#pragma once

#include <immintrin.h>

#include <cstdint>

#include "simd/channels/approx/approx_state_x86.h"
#include "simd/channel_kernels.h"

namespace ubd::avx2 {

namespace detail {
inline __m256 scalar_lanes(__m256 x, float (*f)(float)) {
  alignas(32) float v[8];
  _mm256_store_ps(v, x);
  for (float& e : v) e = f(e);
  return _mm256_load_ps(v);
}
}  // namespace detail

// `a` = approx_state(), fetched once per kernel call (not per vector).
inline __m256 reference_rcp8(__m256 x, const Approx& a) {
  const __m256i u = _mm256_castps_si256(x);
  const __m256i e = _mm256_and_si256(_mm256_srli_epi32(u, 23), _mm256_set1_epi32(0xff));
  // Fast path: exponent in [1, 252] (normal input, result neither infinite nor flushed).
  const __m256i bad = _mm256_or_si256(_mm256_cmpeq_epi32(e, _mm256_setzero_si256()),
                                      _mm256_cmpgt_epi32(e, _mm256_set1_epi32(252)));
  if (!_mm256_testz_si256(bad, bad)) return detail::scalar_lanes(x, reference_rcp);
  if (a.hardware) return _mm256_rcp_ps(x);
  const __m256i k = _mm256_and_si256(_mm256_srli_epi32(u, 11), _mm256_set1_epi32(0xfff));
  const __m256i t = _mm256_i32gather_epi32(a.rcp, k, 4);
  // The table result is for an input in [1, 2): lower its exponent by the input's.
  const __m256i shift = _mm256_slli_epi32(_mm256_sub_epi32(e, _mm256_set1_epi32(127)), 23);
  const __m256i sign = _mm256_and_si256(u, _mm256_set1_epi32(static_cast<int>(0x80000000u)));
  return _mm256_castsi256_ps(_mm256_or_si256(_mm256_sub_epi32(t, shift), sign));
}

inline __m256 reference_rsqrt8(__m256 x, const Approx& a) {
  const __m256i u = _mm256_castps_si256(x);
  const __m256i e = _mm256_and_si256(_mm256_srli_epi32(u, 23), _mm256_set1_epi32(0xff));
  const __m256i zero_or_denormal = _mm256_cmpeq_epi32(e, _mm256_setzero_si256());
  // Fast path: positive normal finite inputs, plus +-0 / denormals (-> +-inf, handled
  // below because flat image regions produce them all the time).
  const __m256i negative = _mm256_cmpgt_epi32(_mm256_setzero_si256(), u);
  const __m256i bad = _mm256_or_si256(_mm256_andnot_si256(zero_or_denormal, negative),
                                      _mm256_cmpeq_epi32(e, _mm256_set1_epi32(0xff)));
  if (!_mm256_testz_si256(bad, bad)) return detail::scalar_lanes(x, reference_rsqrt);
  const __m256i inf = _mm256_or_si256(_mm256_set1_epi32(0x7f800000),
                                      _mm256_and_si256(u, _mm256_set1_epi32(static_cast<int>(0x80000000u))));
  if (a.hardware)
    return _mm256_castsi256_ps(_mm256_blendv_epi8(_mm256_castps_si256(_mm256_rsqrt_ps(x)), inf, zero_or_denormal));
  const __m256i unbiased = _mm256_sub_epi32(e, _mm256_set1_epi32(127));
  const __m256i parity = _mm256_and_si256(unbiased, _mm256_set1_epi32(1));
  const __m256i k = _mm256_or_si256(_mm256_slli_epi32(parity, 12),
                                    _mm256_and_si256(_mm256_srli_epi32(u, 11), _mm256_set1_epi32(0xfff)));
  const __m256i t = _mm256_i32gather_epi32(a.rsqrt, k, 4);
  // (unbiased - parity) is even: halving it is exact (arithmetic shift keeps the sign).
  const __m256i half = _mm256_srai_epi32(_mm256_sub_epi32(unbiased, parity), 1);
  const __m256i r = _mm256_sub_epi32(t, _mm256_slli_epi32(half, 23));
  return _mm256_castsi256_ps(_mm256_blendv_epi8(r, inf, zero_or_denormal));
}

// reference_rcp for positive x whose exponent field is in [1, 252] (input and reciprocal
// normal: reference_rcp8's special-case test could never fire), e.g. the LUV denominator.
inline __m256 rcp_positive_normal8(__m256 x, const Approx& a) {
  if (a.hardware) return _mm256_rcp_ps(x);
  const __m256i u = _mm256_castps_si256(x);
  const __m256i index = _mm256_and_si256(_mm256_srli_epi32(u, 11), _mm256_set1_epi32(0xfff));
  const __m256i t = _mm256_i32gather_epi32(a.rcp, index, 4);
  // The table result is for an input in [1, 2): lower its exponent by the input's.
  const __m256i exponent = _mm256_and_si256(u, _mm256_set1_epi32(0x7f800000));
  const __m256i shift = _mm256_sub_epi32(exponent, _mm256_set1_epi32(127 << 23));
  return _mm256_castsi256_ps(_mm256_sub_epi32(t, shift));
}

// The two as functors for the family templates (the state fetched once per kernel call).
struct ReferenceRcp {
  Approx approx = approx_state();
  __m256 operator()(__m256 x) const { return reference_rcp8(x, approx); }
};
struct ReferenceRcpPositiveNormal {
  Approx approx = approx_state();
  __m256 operator()(__m256 x) const { return rcp_positive_normal8(x, approx); }
};

}  // namespace ubd::avx2
