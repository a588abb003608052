// Tables behind simd/avx2/channel_approx.h, built once from the scalar reference functions
// (so the vector forms cannot drift from them). Static storage, no heap.
#include "simd/avx2/fp_contract_off.h"  // first: see there

#include <cstring>

#include "simd/avx2/channel_approx.h"

namespace ubd::avx2 {
namespace {

std::int32_t bits_of(float f) {
  std::int32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

struct ApproxTables {
  std::int32_t rcp[4096];
  std::int32_t rsqrt[8192];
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

const std::int32_t* rcp_mantissa_table() { return tables().rcp; }
const std::int32_t* rsqrt_mantissa_table() { return tables().rsqrt; }

}  // namespace ubd::avx2
