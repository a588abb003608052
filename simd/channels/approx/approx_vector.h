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
// Written once on GCC/Clang vector extensions over the ISA's lanes L (simd/lanes/lanes_<isa>.h:
// the int32 bits of L::V as a vector the integer operators apply to, which compile to the ISA's
// own instructions). L adds to its plain operations:
//   static bool any(I mask);                       // some lane of a comparison mask set
//   static I gather_int(const int32_t*, I index);  // optional: a gather (else kLanes loads)
//   static V hardware_rcp(V); hardware_rsqrt(V);   // optional: rcpps / rsqrtps
// and the ISA's state function (simd/channels/approx/approx_state.h) is the kState parameter.
#pragma once

#include <cstdint>
#include <type_traits>

#include "simd/channel_kernels.h"
#include "simd/channels/approx/approx_state.h"

// GCC drops the alignment attribute of __m128 / __m256 / NEON types used as template arguments
// and warns; the templates here only take their sizes and pass them by value, so nothing depends
// on it.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wignored-attributes"

namespace ubd::approx_vector {
// Internal linkage: each ISA's file compiles its own copy with its own instruction set flags.
namespace {

// The int32 lanes of a float vector type V, as vectors the integer operators apply to.
template <class V>
struct BitsOf {
  typedef std::int32_t Int32s __attribute__((vector_size(sizeof(V))));
  typedef std::uint32_t Uint32s __attribute__((vector_size(sizeof(V))));
};

template <class L, class = void>
struct HasGather : std::false_type {};
template <class L>
struct HasGather<L, std::void_t<decltype(L::gather_int(nullptr, typename L::I{}))>> : std::true_type {};
template <class L, class = void>
struct HasHardwareApprox : std::false_type {};
template <class L>
struct HasHardwareApprox<L, std::void_t<decltype(L::hardware_rcp(typename L::V{}))>> : std::true_type {};

// L plus the rcp/rsqrt forms, with the names the family templates use
// (simd/channels/gradient/grad_mag_vector.h).
template <class L, ApproxState (*kState)()>
struct Approximations : L {
  using typename L::V;
  using S = typename BitsOf<V>::Int32s;
  using U = typename BitsOf<V>::Uint32s;
  using Approx = ApproxState;
  static constexpr bool kHardwareApprox = HasHardwareApprox<L>::value;

  static Approx approx() { return kState(); }

  // reference_rcp for every input.
  static V reference_rcp(V x, const Approx& a) {
    const S u = (S)x;
    const S e = exponent_field(u);
    // Fast path: exponent in [1, 252] (normal input, result neither infinite nor flushed).
    if (any_set((e == 0) | (e > 252))) return on_each_lane(x, ubd::reference_rcp);
    if constexpr (kHardwareApprox) {
      if (a.hardware) return L::hardware_rcp(x);
    }
    const S t = lookup(a.rcp, mantissa_index(u));
    // The table result is for an input in [1, 2): lower its exponent by the input's.
    return (V)((t - shift_left(e - 127, 23)) | (u & kSignBit));
  }

  // reference_rsqrt for every input.
  static V reference_rsqrt(V x, const Approx& a) {
    const S u = (S)x;
    const S e = exponent_field(u);
    const S zero_or_denormal = e == 0;
    // Fast path: positive normal finite inputs, plus +-0 / denormals (-> +-inf, handled
    // below because flat image regions produce them all the time).
    const S negative = u < 0;
    if (any_set((negative & ~zero_or_denormal) | (e == 0xff))) return on_each_lane(x, ubd::reference_rsqrt);
    const S inf = (u & kSignBit) | 0x7f800000;
    return (V)(zero_or_denormal ? inf : (S)rsqrt_positive_normal(x, a));
  }

  // reference_rcp for positive x whose exponent field is in [1, 252] (input and reciprocal
  // normal: reference_rcp's special-case test could never fire), e.g. the LUV denominator.
  static V rcp_positive_normal(V x, const Approx& a) {
    if constexpr (kHardwareApprox) {
      if (a.hardware) return L::hardware_rcp(x);
    }
    const S u = (S)x;
    const S t = lookup(a.rcp, mantissa_index(u));
    // The table result is for an input in [1, 2): lower its exponent by the input's.
    return (V)(t - ((u & 0x7f800000) - (127 << 23)));
  }

  // reference_rsqrt for positive normal finite x (reference_rsqrt's fast path, no checks).
  static V rsqrt_positive_normal(V x, const Approx& a) {
    if constexpr (kHardwareApprox) {
      if (a.hardware) return L::hardware_rsqrt(x);
    }
    const S u = (S)x;
    const S unbiased = logical_shift_right(u, 23) - 127;
    const S parity = unbiased & 1;
    const S t = lookup(a.rsqrt, shift_left(parity, 12) | mantissa_index(u));
    // (unbiased - parity) is even: halving it is exact (arithmetic shift keeps the sign).
    return (V)(t - shift_left((unbiased - parity) >> 1, 23));
  }

 private:
  static bool any_set(S mask) { return L::any((typename L::I)mask); }
  // table[index] per lane.
  static S lookup(const std::int32_t* table, S index) {
    if constexpr (HasGather<L>::value) {
      return (S)L::gather_int(table, (typename L::I)index);
    } else {
      S r{};
      for (int i = 0; i < L::kLanes; ++i) r[i] = table[index[i]];
      return r;
    }
  }

  static constexpr std::int32_t kSignBit = static_cast<std::int32_t>(0x80000000u);
  static S logical_shift_right(S v, int n) { return (S)((U)v >> n); }
  static S shift_left(S v, int n) { return (S)((U)v << n); }  // as unsigned: no signed overflow
  static S exponent_field(S u) { return logical_shift_right(u, 23) & 0xff; }
  static S mantissa_index(S u) { return logical_shift_right(u, 11) & 0xfff; }
  // Out of line and cold: the rare special lanes' scalar calls stay out of the kernels' loops
  // (inlined, their stack array and call made the loops spill).
  [[gnu::noinline, gnu::cold]] static V on_each_lane(V x, float (*f)(float)) {
    float v[L::kLanes];
    L::store(v, x);
    for (float& e : v) e = f(e);
    return L::load(v);
  }
};

// The two as functors for the family templates (the state fetched once per kernel call).
template <class L, ApproxState (*kState)()>
struct ReferenceRcp {
  ApproxState approx = kState();
  typename L::V operator()(typename L::V x) const { return Approximations<L, kState>::reference_rcp(x, approx); }
};
template <class L, ApproxState (*kState)()>
struct ReferenceRcpPositiveNormal {
  ApproxState approx = kState();
  typename L::V operator()(typename L::V x) const { return Approximations<L, kState>::rcp_positive_normal(x, approx); }
};

}  // namespace
}  // namespace ubd::approx_vector

#pragma GCC diagnostic pop
