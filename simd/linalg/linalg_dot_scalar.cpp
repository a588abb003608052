// Reference dot product: one running sum in index order (the specification).
#include "simd/linalg_kernels.h"

namespace ubd::scalar {

float dot(const float* a, const float* b, std::size_t n) {
  float s = 0.0f;
  for (std::size_t i = 0; i < n; ++i) s += a[i] * b[i];
  return s;
}

}  // namespace ubd::scalar
