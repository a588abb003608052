// Helpers of the cross-ISA tests: which vector ISAs this machine runs, and the bits of a
// float (bit-exact comparisons tell -0 from +0 and keep NaN payloads).
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "simd/isa.h"

namespace ubd::test {

// The vector ISAs compiled in and supported by this CPU (or emulator), in kVectorIsas order.
inline std::vector<Isa> available_vector_isas() {
  std::vector<Isa> out;
  for (Isa isa : kVectorIsas)
    if (isa_available(isa)) out.push_back(isa);
  return out;
}

inline std::uint32_t float_bits(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

// Puts the active ISA back when a test that forces others ends.
class RestoreIsa {
 public:
  RestoreIsa() : saved_(active_isa()) {}
  ~RestoreIsa() { force_isa(saved_); }
  RestoreIsa(const RestoreIsa&) = delete;
  RestoreIsa& operator=(const RestoreIsa&) = delete;

 private:
  Isa saved_;
};

}  // namespace ubd::test
