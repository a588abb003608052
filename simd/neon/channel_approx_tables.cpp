// Tables behind simd/neon/channel_approx.h: the shared mantissa tables of
// simd/approx_mantissa_tables.h (built from the scalar reference functions).
#include "simd/neon/fp_contract_off.h"  // first: see there

#include "simd/approx_mantissa_tables.h"
#include "simd/neon/channel_approx.h"

namespace ubd::neon {

const std::uint32_t* rcp_mantissa_table() { return reference_rcp_mantissa_bits(); }
const std::uint32_t* rsqrt_mantissa_table() { return reference_rsqrt_mantissa_bits(); }

}  // namespace ubd::neon
