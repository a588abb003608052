// Inline forms of reference_rcp / reference_rsqrt (simd/channel_kernels.h) for the scalar
// kernels' inner loops; the tables and their provenance are in reference_approx.cpp.
#pragma once

#include <cstdint>
#include <cstring>

namespace ubd::detail {

constexpr int kReferenceRcpEntries = 4096;     // one per 12-bit mantissa
constexpr int kReferenceRsqrtEntries = 8192;   // per 12-bit mantissa, even and odd exponent
extern const std::uint16_t kReferenceRcpTable[kReferenceRcpEntries];
extern const std::uint16_t kReferenceRsqrtTable[kReferenceRsqrtEntries];

constexpr std::uint32_t kSignBit = 0x80000000u;
constexpr std::uint32_t kInfinity = 0x7f800000u;
constexpr int kMantissaBits = 23;
constexpr int kTableBits = 12;
constexpr int kDroppedBits = kMantissaBits - kTableBits;
constexpr std::uint32_t kResultBase = 126u << kTableBits;  // entries are offsets from 0.5

inline std::uint32_t bits_of(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}
inline float float_of(std::uint32_t u) {
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

float reference_rcp_special(float x);    // zero, denormal, infinity, NaN
float reference_rsqrt_special(float x);  // zero, denormal, negative, infinity, NaN

inline float reference_rcp_inline(float x) {
  const std::uint32_t u = bits_of(x);
  const int exponent = static_cast<int>((u >> kMantissaBits) & 0xffu);
  if (exponent == 0 || exponent == 0xff) return reference_rcp_special(x);
  const std::uint32_t r = (kReferenceRcpTable[(u & 0x7fffffu) >> kDroppedBits] + kResultBase) << kDroppedBits;
  const int r_exponent = static_cast<int>(r >> kMantissaBits) - (exponent - 127);
  if (r_exponent <= 0) return float_of(u & kSignBit);  // tiny results are flushed to zero
  return float_of((u & kSignBit) | static_cast<std::uint32_t>(r_exponent) << kMantissaBits | (r & 0x7fffffu));
}

inline float reference_rsqrt_inline(float x) {
  const std::uint32_t u = bits_of(x);
  const int exponent = static_cast<int>((u >> kMantissaBits) & 0xffu);
  if (exponent == 0 || exponent == 0xff || (u & kSignBit) != 0) return reference_rsqrt_special(x);
  const int unbiased = exponent - 127;
  const int parity = unbiased & 1;
  const std::uint32_t r =
      (kReferenceRsqrtTable[(parity << kTableBits) | ((u & 0x7fffffu) >> kDroppedBits)] + kResultBase)
      << kDroppedBits;
  const int r_exponent = static_cast<int>(r >> kMantissaBits) - (unbiased - parity) / 2;
  return float_of(static_cast<std::uint32_t>(r_exponent) << kMantissaBits | (r & 0x7fffffu));
}

}  // namespace ubd::detail
