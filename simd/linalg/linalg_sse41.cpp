// The SSE4.1 dot and matrix-vector products: simd/linalg/linalg_vector.h bound to the lanes.
#include "simd/lanes/lanes_sse41.h"
#include "simd/linalg/linalg_vector.h"
#include "simd/linalg_kernels.h"

namespace ubd::sse41 {

float dot(const float* a, const float* b, std::size_t n) { return linalg_vector::dot<Lanes>(a, b, n); }

void matvec(const float* A, std::size_t rows, std::size_t cols, std::size_t row_stride, const float* x, float* y) {
  linalg_vector::matvec<Lanes>(A, rows, cols, row_stride, x, y);
}

}  // namespace ubd::sse41
