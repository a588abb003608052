// The NEON policy of the rcp/rsqrt emulation (simd/channels/approx/approx_vector.h, which says
// why the results are emulated): no gather, so a lookup is four scalar loads, and no
// instruction path (vrecpe / vrsqrte return 8-bit estimates that differ from the x86
// rcpps/rsqrtps values the reference, and the golden outputs, carry).
//
// Include simd/lanes/fp_contract_off.h first in every file that includes this one.
#pragma once

#include <arm_neon.h>

#include <cstdint>

#include "simd/channels/approx/approx_vector.h"
#include "simd/lanes/lanes_neon.h"
#include "simd/lanes/neon_util.h"

namespace ubd::neon {
// Internal linkage: see simd/lanes/lanes_sse41.h.
namespace {

struct ApproxLanes : Lanes {
  typedef std::int32_t Int32s __attribute__((vector_size(16)));
  typedef std::uint32_t Uint32s __attribute__((vector_size(16)));
  static Int32s bits(V x) { return (Int32s)vreinterpretq_s32_f32(x); }
  static V floats(Int32s b) { return vreinterpretq_f32_s32((int32x4_t)b); }
  static bool any(Int32s mask) { return any_lane((uint32x4_t)mask); }
  static Int32s select_bits(Int32s mask, Int32s if_set, Int32s if_clear) {
    return (Int32s)vbslq_s32((uint32x4_t)mask, (int32x4_t)if_set, (int32x4_t)if_clear);
  }
  static Int32s lookup_bits(const std::int32_t* t, Int32s i) { return Int32s{t[i[0]], t[i[1]], t[i[2]], t[i[3]]}; }
  static constexpr bool kHardwareApprox = false;
  static ApproxState approx_state() { return neon::approx_state(); }
};

using ReferenceRcp = approx_vector::ReferenceRcp<ApproxLanes>;
using ReferenceRcpPositiveNormal = approx_vector::ReferenceRcpPositiveNormal<ApproxLanes>;

}  // namespace
}  // namespace ubd::neon
