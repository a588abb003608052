// The NEON magnitude normalisation in both arithmetics: simd/channels/gradient/grad_mag_norm_vector.h
// bound to the NEON lanes and reference reciprocal.
#include "simd/lanes/fp_contract_off_neon.h"  // first: see there

#include "simd/channels/approx/approx_neon.h"
#include "simd/channels/gradient/grad_mag_norm_vector.h"
#include "simd/channels/table/channel_kernels_neon.h"
#include "simd/lanes/lanes_neon.h"

namespace ubd::neon {

void grad_mag_norm(float* mag, const float* smooth, std::ptrdiff_t stride, int width, int height,
                   float norm_const) {
  using Divide = grad_mag_norm_vector::ReferenceDivide<Lanes, ReferenceRcp>;
  grad_mag_norm_vector::grad_mag_norm<Lanes, Divide>(mag, smooth, stride, width, height, norm_const);
}

namespace portable {

void grad_mag_norm(float* mag, const float* smooth, std::ptrdiff_t stride, int width, int height,
                   float norm_const) {
  using Divide = grad_mag_norm_vector::CorrectlyRoundedDivide<Lanes>;
  grad_mag_norm_vector::grad_mag_norm<Lanes, Divide>(mag, smooth, stride, width, height, norm_const);
}

}  // namespace portable

}  // namespace ubd::neon
