// NEON forms of the reference's approximate reciprocal and reciprocal square root
// (reference_rcp / reference_rsqrt of simd/channel_kernels.h), for the channel kernels.
//
// Why not vrecpe / vrsqrte: they return 8-bit estimates that differ from the x86
// rcpps/rsqrtps values the reference (and the golden outputs) carry. The reference
// results depend only on the top 12 mantissa bits (rsqrt: plus exponent parity) and scale
// exactly with the exponent, so a lookup in a table built once from reference_rcp /
// reference_rsqrt themselves, plus an exponent adjustment, gives the same bits for every
// normal input. Lanes outside that fast path (zero, denormals, inf, NaN, negative rsqrt,
// results that would flush) go through the scalar functions.
#pragma once

#include <arm_neon.h>

#include <cstdint>

#include "simd/channel_kernels.h"
#include "simd/lanes/neon_util.h"

namespace ubd::neon {

// Result bits of reference_rcp(1 + k/4096), k in [0, 4096).
const std::uint32_t* rcp_mantissa_table();
// Result bits of reference_rsqrt((1 + k/4096) * 2^p) at index p*4096 + k, p in {0, 1}.
const std::uint32_t* rsqrt_mantissa_table();

namespace detail {
inline float32x4_t scalar_lanes(float32x4_t x, float (*f)(float)) {
  float v[4];
  vst1q_f32(v, x);
  for (float& e : v) e = f(e);
  return vld1q_f32(v);
}
}  // namespace detail

// `table` = rcp_mantissa_table() (fetched once per kernel call).
inline float32x4_t reference_rcp4(float32x4_t x, const std::uint32_t* table) {
  const uint32x4_t u = vreinterpretq_u32_f32(x);
  const uint32x4_t e = vandq_u32(vshrq_n_u32(u, 23), vdupq_n_u32(0xff));
  // Fast path: exponent in [1, 252] (normal input, result neither infinite nor flushed).
  const uint32x4_t bad = vorrq_u32(vceqq_u32(e, vdupq_n_u32(0)), vcgtq_u32(e, vdupq_n_u32(252)));
  if (any_lane(bad)) return detail::scalar_lanes(x, reference_rcp);
  const int32x4_t k = vreinterpretq_s32_u32(vandq_u32(vshrq_n_u32(u, 11), vdupq_n_u32(0xfff)));
  const uint32x4_t t = lookup4(table, k);
  // The table result is for an input in [1, 2): lower its exponent by the input's.
  const uint32x4_t shift = vshlq_n_u32(vsubq_u32(e, vdupq_n_u32(127)), 23);
  const uint32x4_t sign = vandq_u32(u, vdupq_n_u32(0x80000000u));
  return vreinterpretq_f32_u32(vorrq_u32(vsubq_u32(t, shift), sign));
}

// `table` = rsqrt_mantissa_table().
inline float32x4_t reference_rsqrt4(float32x4_t x, const std::uint32_t* table) {
  const uint32x4_t u = vreinterpretq_u32_f32(x);
  const uint32x4_t e = vandq_u32(vshrq_n_u32(u, 23), vdupq_n_u32(0xff));
  const uint32x4_t zero_or_denormal = vceqq_u32(e, vdupq_n_u32(0));
  // Fast path: positive normal finite inputs, plus +-0 / denormals (-> +-inf, handled
  // below because flat image regions produce them all the time).
  const uint32x4_t negative = vtstq_u32(u, vdupq_n_u32(0x80000000u));
  const uint32x4_t bad = vorrq_u32(vbicq_u32(negative, zero_or_denormal), vceqq_u32(e, vdupq_n_u32(0xff)));
  if (any_lane(bad)) return detail::scalar_lanes(x, reference_rsqrt);
  const int32x4_t unbiased = vsubq_s32(vreinterpretq_s32_u32(e), vdupq_n_s32(127));
  const int32x4_t parity = vandq_s32(unbiased, vdupq_n_s32(1));
  const int32x4_t k = vorrq_s32(vshlq_n_s32(parity, 12),
                                vreinterpretq_s32_u32(vandq_u32(vshrq_n_u32(u, 11), vdupq_n_u32(0xfff))));
  const uint32x4_t t = lookup4(table, k);
  // (unbiased - parity) is even: halving it is exact (arithmetic shift keeps the sign).
  const int32x4_t half = vshrq_n_s32(vsubq_s32(unbiased, parity), 1);
  const uint32x4_t r = vsubq_u32(t, vreinterpretq_u32_s32(vshlq_n_s32(half, 23)));
  const uint32x4_t inf = vorrq_u32(vdupq_n_u32(0x7f800000u), vandq_u32(u, vdupq_n_u32(0x80000000u)));
  return vreinterpretq_f32_u32(vbslq_u32(zero_or_denormal, inf, r));
}

// reference_rcp for positive x whose exponent field is in [1, 252] (input and reciprocal
// normal: reference_rcp4's special-case test could never fire), e.g. the LUV denominator.
inline float32x4_t rcp_positive_normal4(float32x4_t x, const std::uint32_t* table) {
  const uint32x4_t u = vreinterpretq_u32_f32(x);
  const uint32x4_t t = lookup4(table, vreinterpretq_s32_u32(vandq_u32(vshrq_n_u32(u, 11), vdupq_n_u32(0xfff))));
  // The table result is for an input in [1, 2): lower its exponent by the input's.
  const uint32x4_t shift = vsubq_u32(vandq_u32(u, vdupq_n_u32(0x7f800000u)), vdupq_n_u32(127u << 23));
  return vreinterpretq_f32_u32(vsubq_u32(t, shift));
}

// The two as functors for the family templates.
struct ReferenceRcp {
  const std::uint32_t* table = rcp_mantissa_table();
  float32x4_t operator()(float32x4_t x) const { return reference_rcp4(x, table); }
};
struct ReferenceRcpPositiveNormal {
  const std::uint32_t* table = rcp_mantissa_table();
  float32x4_t operator()(float32x4_t x) const { return rcp_positive_normal4(x, table); }
};

}  // namespace ubd::neon
