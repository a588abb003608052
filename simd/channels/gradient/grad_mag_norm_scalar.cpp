// Magnitude normalisation M / (S + c), S the radius-5 triangle filter of M (computed by the
// caller with conv_tri): reference arithmetic computes it as the reference does, M * rcp(S + c)
// with its approximate reciprocal (reference_rcp); portable arithmetic divides, correctly
// rounded.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/table/channel_scalar.h"
#include "simd/channels/approx/reference_approx.h"

namespace ubd::scalar {

void grad_mag_norm(float* mag, const float* smooth, std::ptrdiff_t stride, int width, int height, float norm_const) {
  for (int y = 0; y < height; ++y) {
    float* m = mag + y * stride;
    const float* s = smooth + y * stride;
    for (int x = 0; x < width; ++x) m[x] = m[x] * detail::reference_rcp_inline(s[x] + norm_const);
  }
}

namespace portable {

void grad_mag_norm(float* mag, const float* smooth, std::ptrdiff_t stride, int width, int height, float norm_const) {
  for (int y = 0; y < height; ++y) {
    float* m = mag + y * stride;
    const float* s = smooth + y * stride;
    for (int x = 0; x < width; ++x) m[x] = m[x] / (s[x] + norm_const);
  }
}

}  // namespace portable

}  // namespace ubd::scalar
