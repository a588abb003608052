// Tables behind simd/neon/channel_approx.h, built once from the scalar reference functions
// (so the vector forms cannot drift from them). Static storage, no heap.
#include "simd/neon/fp_contract_off.h"  // first: see there

#include <cstring>

#include "simd/neon/channel_approx.h"

namespace ubd::neon {
namespace {

std::uint32_t bits_of(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

struct ApproxTables {
  std::uint32_t rcp[4096];
  std::uint32_t rsqrt[8192];
  ApproxTables() {
    for (int k = 0; k < 4096; ++k) {
      const float m = 1.0f + static_cast<float>(k) / 4096.0f;  // exact: 12 mantissa bits
      rcp[k] = bits_of(reference_rcp(m));
      rsqrt[k] = bits_of(reference_rsqrt(m));
      rsqrt[4096 + k] = bits_of(reference_rsqrt(2.0f * m));
    }
  }
};

const ApproxTables& tables() {
  static const ApproxTables t;
  return t;
}

}  // namespace

const std::uint32_t* rcp_mantissa_table() { return tables().rcp; }
const std::uint32_t* rsqrt_mantissa_table() { return tables().rsqrt; }

}  // namespace ubd::neon
