// The NEON rcp/rsqrt state (simd/channels/approx/approx_state.h): the shared mantissa tables of
// simd/channels/approx/approx_mantissa_tables.h (built from the scalar reference functions), as
// the signed lanes the lookups take, and never the instructions.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/approx/approx_mantissa_tables.h"
#include "simd/channels/approx/approx_state.h"

namespace ubd::neon {

ApproxState approx_state() {
  return ApproxState{reinterpret_cast<const std::int32_t*>(reference_rcp_mantissa_bits()),
                     reinterpret_cast<const std::int32_t*>(reference_rsqrt_mantissa_bits()), false};
}

}  // namespace ubd::neon
