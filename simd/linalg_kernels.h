// Linear-algebra kernels of the pose classifier: dot products and row-major matrix-vector
// products (the projection of a feature vector onto the pose model's matrices).
//
// One table per ISA; linalg_kernels() returns the table of active_isa() (scalar fallback).
// The scalar table is the specification. The vector versions sum in a different order
// (several partial sums, fused multiply-add), so they agree with it to rounding only:
// |simd - scalar| <= 1e-5 * sum_i |a_i * b_i| (asserted in tests/unit/linalg_kernels_test.cpp).
#pragma once

#include <cstddef>

#include "simd/isa.h"

namespace ubd {

struct LinalgKernels {
  // sum_i a[i] * b[i], n >= 0 (0 gives 0). No alignment required.
  float (*dot)(const float* a, const float* b, std::size_t n);
  // y[r] = sum_c A[r * row_stride + c] * x[c] for r < rows; row_stride >= cols (floats).
  // y must not alias A or x.
  void (*matvec)(const float* A, std::size_t rows, std::size_t cols, std::size_t row_stride, const float* x, float* y);
};

const LinalgKernels& linalg_kernels();             // table of active_isa()
const LinalgKernels& linalg_kernels_for(Isa isa);  // a given ISA (scalar when not compiled in)

namespace scalar {
float dot(const float* a, const float* b, std::size_t n);
void matvec(const float* A, std::size_t rows, std::size_t cols, std::size_t row_stride, const float* x, float* y);
}  // namespace scalar
// The vector kernels, with the specification's signatures.
namespace sse41 {
decltype(scalar::dot) dot;
decltype(scalar::matvec) matvec;
}  // namespace sse41
namespace avx2 {
decltype(scalar::dot) dot;
decltype(scalar::matvec) matvec;
}  // namespace avx2
namespace neon {
decltype(scalar::dot) dot;
decltype(scalar::matvec) matvec;
}  // namespace neon

}  // namespace ubd
