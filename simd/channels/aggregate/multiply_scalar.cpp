// In-place scaling of a plane (the pyramid's power-law correction (s / s_exact)^-lambda).
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/table/channel_scalar.h"

namespace ubd::scalar {

void multiply(float* data, std::ptrdiff_t stride, int width, int height, float factor) {
  for (int y = 0; y < height; ++y) {
    float* row = data + y * stride;
    for (int x = 0; x < width; ++x) row[x] *= factor;
  }
}

}  // namespace ubd::scalar
