// The reference's approximate reciprocal and reciprocal square root (reference_rcp /
// reference_rsqrt of simd/channel_kernels.h) on vectors, written once for every vector ISA.
//
// Why not the plain rcpps / rsqrtps (or vrecpe / vrsqrte): their results are implementation-
// defined and differ between CPU vendors (and from the tables the golden outputs were made
// with). The reference results depend only on the top 12 mantissa bits (rsqrt: plus exponent
// parity) and scale exactly with the exponent, so a lookup in a table built once from
// reference_rcp / reference_rsqrt themselves, plus an exponent adjustment, gives the same bits
// for every normal input. Lanes outside that fast path (zero, denormals, inf, NaN, negative
// rsqrt, results that would flush) go through the scalar functions, so every input gives
// exactly the scalar result.
//
// Where this CPU's rcpps / rsqrtps have been checked to give the table values (once, on first
// use: simd/channels/approx/approx_check_vector.h), the instruction replaces the lookup.
//
// The bit manipulation is written on GCC/Clang vector extensions (Int32s: the ISA's int32
// lanes), which compile to the ISA's own integer instructions; the policy B
// (ApproxLanes in simd/channels/approx/approx_<isa>.h) adds to its Lanes:
//   Int32s, Uint32s;  bits(V) -> Int32s;  floats(Int32s) -> V;
//   any(mask) -> bool;  select_bits(mask, if_set, if_clear);  lookup_bits(const int32_t* table, index);
//   kHardwareApprox, hardware_rcp(V), hardware_rsqrt(V) (the instructions, if it has them);
//   approx_state() (simd/channels/approx/approx_state.h).
#pragma once

#include <cstdint>

#include "simd/channel_kernels.h"
#include "simd/channels/approx/approx_state.h"

namespace ubd::approx_vector {
// Internal linkage: each ISA's file compiles its own copy with its own instruction set flags.
namespace {

// B's Lanes plus the rcp/rsqrt forms, with the names the family templates use
// (simd/channels/gradient/grad_mag_vector.h).
template <class B>
struct Approximations : B {
  using typename B::V;
  using S = typename B::Int32s;
  using U = typename B::Uint32s;
  using Approx = ApproxState;

  static Approx approx() { return B::approx_state(); }

  // reference_rcp for every input.
  static V reference_rcp(V x, const Approx& a) {
    const S u = B::bits(x);
    const S e = exponent_field(u);
    // Fast path: exponent in [1, 252] (normal input, result neither infinite nor flushed).
    if (B::any((e == 0) | (e > 252))) return on_each_lane(x, ubd::reference_rcp);
    if constexpr (B::kHardwareApprox) {
      if (a.hardware) return B::hardware_rcp(x);
    }
    const S t = B::lookup_bits(a.rcp, mantissa_index(u));
    // The table result is for an input in [1, 2): lower its exponent by the input's.
    return B::floats((t - shift_left(e - 127, 23)) | (u & kSignBit));
  }

  // reference_rsqrt for every input.
  static V reference_rsqrt(V x, const Approx& a) {
    const S u = B::bits(x);
    const S e = exponent_field(u);
    const S zero_or_denormal = e == 0;
    // Fast path: positive normal finite inputs, plus +-0 / denormals (-> +-inf, handled
    // below because flat image regions produce them all the time).
    const S negative = u < 0;
    if (B::any((negative & ~zero_or_denormal) | (e == 0xff))) return on_each_lane(x, ubd::reference_rsqrt);
    const S inf = (u & kSignBit) | 0x7f800000;
    return B::floats(B::select_bits(zero_or_denormal, inf, B::bits(rsqrt_positive_normal(x, a))));
  }

  // reference_rcp for positive x whose exponent field is in [1, 252] (input and reciprocal
  // normal: reference_rcp's special-case test could never fire), e.g. the LUV denominator.
  static V rcp_positive_normal(V x, const Approx& a) {
    if constexpr (B::kHardwareApprox) {
      if (a.hardware) return B::hardware_rcp(x);
    }
    const S u = B::bits(x);
    const S t = B::lookup_bits(a.rcp, mantissa_index(u));
    // The table result is for an input in [1, 2): lower its exponent by the input's.
    return B::floats(t - ((u & 0x7f800000) - (127 << 23)));
  }

  // reference_rsqrt for positive normal finite x (reference_rsqrt's fast path, no checks).
  static V rsqrt_positive_normal(V x, const Approx& a) {
    if constexpr (B::kHardwareApprox) {
      if (a.hardware) return B::hardware_rsqrt(x);
    }
    const S u = B::bits(x);
    const S unbiased = logical_shift_right(u, 23) - 127;
    const S parity = unbiased & 1;
    const S t = B::lookup_bits(a.rsqrt, shift_left(parity, 12) | mantissa_index(u));
    // (unbiased - parity) is even: halving it is exact (arithmetic shift keeps the sign).
    return B::floats(t - shift_left((unbiased - parity) >> 1, 23));
  }

 private:
  static constexpr std::int32_t kSignBit = static_cast<std::int32_t>(0x80000000u);
  static S logical_shift_right(S v, int n) { return (S)((U)v >> n); }
  static S shift_left(S v, int n) { return (S)((U)v << n); }  // as unsigned: no signed overflow
  static S exponent_field(S u) { return logical_shift_right(u, 23) & 0xff; }
  static S mantissa_index(S u) { return logical_shift_right(u, 11) & 0xfff; }
  // Out of line and cold: the rare special lanes' scalar calls stay out of the kernels' loops
  // (inlined, their stack array and call made the loops spill).
  [[gnu::noinline, gnu::cold]] static V on_each_lane(V x, float (*f)(float)) {
    float v[B::kLanes];
    B::store(v, x);
    for (float& e : v) e = f(e);
    return B::load(v);
  }
};

// The two as functors for the family templates (the state fetched once per kernel call).
template <class B>
struct ReferenceRcp {
  ApproxState approx = B::approx_state();
  typename B::V operator()(typename B::V x) const { return Approximations<B>::reference_rcp(x, approx); }
};
template <class B>
struct ReferenceRcpPositiveNormal {
  ApproxState approx = B::approx_state();
  typename B::V operator()(typename B::V x) const { return Approximations<B>::rcp_positive_normal(x, approx); }
};

}  // namespace
}  // namespace ubd::approx_vector
