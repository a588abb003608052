#include "simd/channels/approx/approx_mantissa_tables.h"

#include <cstring>

#include "simd/channel_kernels.h"

namespace ubd {
namespace {

std::uint32_t bits_of(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

struct MantissaTables {
  std::uint32_t rcp[kApproxMantissaEntries];
  std::uint32_t rsqrt[2 * kApproxMantissaEntries];
  MantissaTables() {
    for (int k = 0; k < kApproxMantissaEntries; ++k) {
      const float m = 1.0f + static_cast<float>(k) / kApproxMantissaEntries;  // exact: 12 mantissa bits
      rcp[k] = bits_of(reference_rcp(m));
      rsqrt[k] = bits_of(reference_rsqrt(m));
      rsqrt[kApproxMantissaEntries + k] = bits_of(reference_rsqrt(2.0f * m));
    }
  }
};

const MantissaTables& tables() {
  static const MantissaTables t;
  return t;
}

}  // namespace

const std::uint32_t* reference_rcp_mantissa_bits() { return tables().rcp; }
const std::uint32_t* reference_rsqrt_mantissa_bits() { return tables().rsqrt; }

}  // namespace ubd
