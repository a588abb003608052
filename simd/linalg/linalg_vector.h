// Dot products and matrix-vector products written once for every vector ISA: two kLanes-wide
// partial sums per dot product (hiding the add latency), four matrix rows per pass sharing
// each load of x; scalar tails. Bound per ISA by linalg_<isa>.cpp.
//
// Specified to rounding only (simd/linalg_kernels.h): the partial sums and the fused
// multiply-adds of L::mul_add sum in another order than the scalar kernels. So these files
// do not include simd/lanes/fp_contract_off.h: the compiler may fuse as their flags allow.
#pragma once

#include <cstddef>

namespace ubd::linalg_vector {
// Internal linkage: each ISA's file compiles its own copy with its own instruction set flags.
namespace {

template <class L>
float dot(const float* a, const float* b, std::size_t n) {
  constexpr std::size_t kLanes = L::kLanes;
  typename L::V s0 = L::zero(), s1 = L::zero();
  std::size_t i = 0;
  for (; i + 2 * kLanes <= n; i += 2 * kLanes) {
    s0 = L::mul_add(s0, L::load(a + i), L::load(b + i));
    s1 = L::mul_add(s1, L::load(a + i + kLanes), L::load(b + i + kLanes));
  }
  for (; i + kLanes <= n; i += kLanes) s0 = L::mul_add(s0, L::load(a + i), L::load(b + i));
  float total = L::reduce_add(L::add(s0, s1));
  for (; i < n; ++i) total += a[i] * b[i];
  return total;
}

template <class L>
void matvec(const float* A, std::size_t rows, std::size_t cols, std::size_t row_stride, const float* x, float* y) {
  constexpr std::size_t kLanes = L::kLanes;
  std::size_t r = 0;
  for (; r + 4 <= rows; r += 4) {
    const float* a0 = A + r * row_stride;
    const float* a1 = a0 + row_stride;
    const float* a2 = a1 + row_stride;
    const float* a3 = a2 + row_stride;
    typename L::V s0 = L::zero(), s1 = L::zero(), s2 = L::zero(), s3 = L::zero();
    std::size_t c = 0;
    for (; c + kLanes <= cols; c += kLanes) {
      const typename L::V xv = L::load(x + c);
      s0 = L::mul_add(s0, L::load(a0 + c), xv);
      s1 = L::mul_add(s1, L::load(a1 + c), xv);
      s2 = L::mul_add(s2, L::load(a2 + c), xv);
      s3 = L::mul_add(s3, L::load(a3 + c), xv);
    }
    float t0 = L::reduce_add(s0), t1 = L::reduce_add(s1), t2 = L::reduce_add(s2), t3 = L::reduce_add(s3);
    for (; c < cols; ++c) {
      t0 += a0[c] * x[c];
      t1 += a1[c] * x[c];
      t2 += a2[c] * x[c];
      t3 += a3[c] * x[c];
    }
    y[r] = t0;
    y[r + 1] = t1;
    y[r + 2] = t2;
    y[r + 3] = t3;
  }
  for (; r < rows; ++r) y[r] = dot<L>(A + r * row_stride, x, cols);
}

}  // namespace
}  // namespace ubd::linalg_vector
