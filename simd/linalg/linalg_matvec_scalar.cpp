// Reference matrix-vector product: one scalar dot product per row.
#include "simd/linalg_kernels.h"

namespace ubd::scalar {

void matvec(const float* A, std::size_t rows, std::size_t cols, std::size_t row_stride, const float* x, float* y) {
  for (std::size_t r = 0; r < rows; ++r) y[r] = dot(A + r * row_stride, x, cols);
}

}  // namespace ubd::scalar
