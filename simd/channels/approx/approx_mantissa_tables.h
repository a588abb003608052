// Result bits of the reference's approximate reciprocal and reciprocal square root per
// 12-bit mantissa (simd/channel_kernels.h: reference_rcp / reference_rsqrt), for the vector
// kernels' table gathers. Built once, from the scalar reference functions themselves, so
// that no ISA's tables can drift from the specification. Static storage, no heap.
#pragma once

#include <cstdint>

namespace ubd {

constexpr int kApproxMantissaEntries = 4096;

// rcp: bits of reference_rcp(1 + k/4096), k in [0, 4096).
const std::uint32_t* reference_rcp_mantissa_bits();
// rsqrt: bits of reference_rsqrt((1 + k/4096) * 2^p) at index p*4096 + k, p in {0, 1}.
const std::uint32_t* reference_rsqrt_mantissa_bits();

}  // namespace ubd
