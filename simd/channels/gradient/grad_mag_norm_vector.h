// Gradient magnitude normalisation written once for every ISA: mag = mag / (smooth + c)
// element-wise, in place, kLanes at a time; the row tail is one masked vector where the lanes
// have masked loads and stores (AVX-512: masked-off lanes compute 0 / c or 0 * rcp(c), never
// stored), else scalar. Bound per ISA by grad_mag_norm_<isa>.cpp.
//
// The division is the arithmetic's (simd/arithmetic.h): the reference's mag * reference_rcp(
// smooth + c) (ReferenceDivide), or the correctly rounded quotient (CorrectlyRoundedDivide),
// bit-exact with simd/channels/gradient/grad_mag_norm_scalar.cpp either way.
#pragma once

#include <cstddef>

#include "simd/channel_kernels.h"

namespace ubd::grad_mag_norm_vector {
// Internal linkage: each ISA's file compiles its own copy with its own instruction set flags.
namespace {

// Rcp: the reference reciprocal of simd/channels/approx/approx_vector.h.
template <class L, class Rcp>
struct ReferenceDivide {
  Rcp rcp;
  typename L::V operator()(typename L::V mag, typename L::V den) const { return L::mul(mag, rcp(den)); }
  static float scalar(float mag, float den) { return mag * reference_rcp(den); }
};

template <class L>
struct CorrectlyRoundedDivide {
  typename L::V operator()(typename L::V mag, typename L::V den) const { return L::div(mag, den); }
  static float scalar(float mag, float den) { return mag / den; }
};

template <class L, class Divide>
void grad_mag_norm(float* mag, const float* smooth, std::ptrdiff_t stride, int width, int height, float norm_const) {
  const Divide divide{};
  const typename L::V c = L::splat(norm_const);
  for (int y = 0; y < height; ++y) {
    float* m = mag + y * stride;
    const float* s = smooth + y * stride;
    int x = 0;
    for (; x + L::kLanes <= width; x += L::kLanes) L::store(m + x, divide(L::load(m + x), L::add(L::load(s + x), c)));
    if constexpr (L::kMaskedTail) {
      const int n = width - x;
      if (n > 0) L::store_first(m + x, divide(L::load_first(m + x, n), L::add(L::load_first(s + x, n), c)), n);
    } else {
      for (; x < width; ++x) m[x] = Divide::scalar(m[x], s[x] + norm_const);
    }
  }
}

}  // namespace
}  // namespace ubd::grad_mag_norm_vector
