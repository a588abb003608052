// The state of an x86 ISA's rcp/rsqrt emulation (simd/channels/approx/approx_vector.h), written
// once for SSE4.1 and AVX2: the shared reference tables (simd/channels/approx/approx_mantissa_tables.h,
// as the signed lanes the lookups take), the check of this CPU's rcpps / rsqrtps against them,
// and the test switch (simd/channels/approx/approx_control_<isa>.h). Bound by
// approx_tables_<isa>.cpp, compiled with that ISA's flags: each checks its own instructions.
#pragma once

#include <atomic>
#include <cstdint>

#include "simd/channels/approx/approx_mantissa_tables.h"
#include "simd/channels/approx/approx_vector.h"

namespace ubd::approx_check_vector {
// Internal linkage: each ISA's file compiles its own copy with its own instruction set flags.
namespace {

template <class L, ApproxState (*kState)()>
class HardwareApprox {
 public:
  static bool agrees() {
    static const bool agrees = check();
    return agrees;
  }
  static void allow(bool allow) { allowed_.store(allow, std::memory_order_relaxed); }
  static ApproxState state() {
    return ApproxState{rcp_table(), rsqrt_table(), allowed_.load(std::memory_order_relaxed) && agrees()};
  }

 private:
  using A = approx_vector::Approximations<L, kState>;
  using V = typename L::V;
  using S = typename A::S;
  static constexpr int kLanes = L::kLanes;

  static const std::int32_t* rcp_table() {
    return reinterpret_cast<const std::int32_t*>(reference_rcp_mantissa_bits());
  }
  static const std::int32_t* rsqrt_table() {
    return reinterpret_cast<const std::int32_t*>(reference_rsqrt_mantissa_bits());
  }

  static bool none(S mask) { return !L::any((typename L::I)mask); }

  static S lane_index() {
    S lanes{};
    for (int i = 0; i < kLanes; ++i) lanes[i] = i;
    return lanes;
  }

  // Hardware vs table path on the inputs with the given exponent and mantissas m, m + step, ...
  static bool same_paths(int exponent, std::int32_t mantissa, std::int32_t step, const ApproxState& gather,
                         bool rsqrt) {
    const V x = (V)((exponent << 23) | ((mantissa + lane_index() * step) & 0x7fffff));
    const ApproxState hardware{gather.rcp, gather.rsqrt, true};
    const V a = rsqrt ? A::reference_rsqrt(x, hardware) : A::reference_rcp(x, hardware);
    const V b = rsqrt ? A::reference_rsqrt(x, gather) : A::reference_rcp(x, gather);
    return none((S)a != (S)b);
  }

  // Hardware result bits for the inputs with the given exponent and mantissas m, m + 1, ...,
  // against one expected value (they share their top 12 mantissa bits when m % kLanes == 0).
  static bool all_equal(V hardware, std::int32_t expected) { return none((S)hardware != expected); }

  // Every mantissa at exponents 127 and 128 (both rsqrt parities; the expected value is the
  // table entry itself, adjusted by the exponent), and at every exponent of the fast paths
  // ([1, 252] rcp, [1, 254] rsqrt) a sample of 2^13 mantissas whose odd stride walks
  // through all the low bits. A few ms, once.
  static bool check() {
    const std::int32_t* rcp = rcp_table();
    const std::int32_t* rsqrt = rsqrt_table();
    const S lanes = lane_index();
    for (std::int32_t m = 0; m < (1 << 23); m += kLanes) {
      const std::int32_t k = m >> 11;
      const V x127 = (V)(((127 << 23) | m) + lanes);
      const V x128 = (V)(((128 << 23) | m) + lanes);
      if (!all_equal(L::hardware_rcp(x127), rcp[k]) || !all_equal(L::hardware_rcp(x128), rcp[k] - (1 << 23)) ||
          !all_equal(L::hardware_rsqrt(x127), rsqrt[k]) || !all_equal(L::hardware_rsqrt(x128), rsqrt[4096 + k]))
        return false;
    }
    const ApproxState gather{rcp, rsqrt, false};
    constexpr std::int32_t kStride = 1021;
    for (int exponent = 1; exponent <= 254; ++exponent)
      for (std::int32_t m = exponent; m < (1 << 13) * kStride; m += kLanes * kStride) {
        if (exponent <= 252 && !same_paths(exponent, m, kStride, gather, false)) return false;
        if (!same_paths(exponent, m, kStride, gather, true)) return false;
      }
    return true;
  }

  static inline std::atomic<bool> allowed_{true};
};

}  // namespace
}  // namespace ubd::approx_check_vector
