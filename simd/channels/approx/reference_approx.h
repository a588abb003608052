// Inline forms of reference_rcp / reference_rsqrt (simd/channel_kernels.h) for the scalar
// kernels' inner loops; the tables and their provenance are in reference_approx.cpp.
#pragma once

#include <cstdint>
#include <cstring>

namespace ubd::detail {

constexpr int kReferenceRcpEntries = 4096;    // one per 12-bit mantissa
constexpr int kReferenceRsqrtEntries = 8192;  // per 12-bit mantissa, even and odd exponent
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

// Fast paths: the table gives the result for the input's mantissa at exponent 0; the
// input's exponent is then subtracted (rcp) or halved and subtracted (rsqrt) directly in
// the exponent field, which cannot underflow for the exponents handled here.
constexpr std::uint32_t kExponentField = 0x7f800000u;
constexpr std::uint32_t kBiasField = 127u << kMantissaBits;
constexpr int kLargestPlainRcpExponent = 252;  // beyond: the result may be flushed to zero

inline float reference_rcp_inline(float x) {
  const std::uint32_t u = bits_of(x);
  const std::uint32_t exponent = (u >> kMantissaBits) & 0xffu;
  if (exponent - 1u >= static_cast<std::uint32_t>(kLargestPlainRcpExponent)) return reference_rcp_special(x);
  const std::uint32_t r = (kReferenceRcpTable[(u & 0x7fffffu) >> kDroppedBits] + kResultBase) << kDroppedBits;
  return float_of((r - ((u & kExponentField) - kBiasField)) | (u & kSignBit));
}

inline float reference_rsqrt_inline(float x) {
  const std::uint32_t u = bits_of(x);
  const std::uint32_t exponent = u >> kMantissaBits;  // sign bit included: negatives go special
  if (exponent - 1u >= 0xfeu) return reference_rsqrt_special(x);
  const int unbiased = static_cast<int>(exponent) - 127;
  const int parity = unbiased & 1;
  const std::uint32_t r =
      (kReferenceRsqrtTable[(parity << kTableBits) | ((u & 0x7fffffu) >> kDroppedBits)] + kResultBase) << kDroppedBits;
  // (unbiased - parity) / 2 == floor(unbiased / 2): an arithmetic shift.
  return float_of(r - static_cast<std::uint32_t>((unbiased >> 1) * (1 << kMantissaBits)));
}

}  // namespace ubd::detail
