// Every compiled-in ISA's linear-algebra kernels against the scalar reference, on awkward
// sizes (0, 1, lengths around every vector width, odd strides, a pose-model-sized matrix).
// Tolerance: the vector kernels sum in another order (partial sums, FMA), so
// |simd - scalar| <= 1e-5 * sum_i |a_i b_i| (plus 1e-30 for all-zero rows); the measured
// worst relative error is printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "simd/isa.h"
#include "simd/linalg_kernels.h"

namespace ubd {
namespace {

constexpr double kRelTol = 1e-5;

std::vector<float> random_vector(std::size_t n, std::mt19937* rng) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> v(n);
  for (auto& x : v) x = u(*rng);
  return v;
}

double abs_dot(const float* a, const float* b, std::size_t n) {
  double s = 0;
  for (std::size_t i = 0; i < n; ++i) s += std::fabs(static_cast<double>(a[i]) * b[i]);
  return s;
}

std::vector<Isa> vector_isas() {
  std::vector<Isa> out;
  for (Isa isa : kVectorIsas)
    if (isa_available(isa)) out.push_back(isa);
  return out;
}

const std::size_t kLengths[] = {0, 1, 2, 3, 4, 5, 7, 8, 9, 15, 16, 17, 31, 33, 63, 64, 65, 255, 756, 2048, 2049, 3024};

TEST(LinalgKernels, ScalarDotIsTheTextbookSum) {
  const float a[] = {1, 2, 3, 4, 5}, b[] = {-1, 0.5f, 2, 0, 1};
  EXPECT_FLOAT_EQ(scalar::dot(a, b, 5), -1 + 1 + 6 + 0 + 5);
  EXPECT_EQ(scalar::dot(a, b, 0), 0.0f);
}

TEST(LinalgKernels, DotMatchesScalarOnEveryIsa) {
  std::mt19937 rng(7);
  if (vector_isas().empty()) GTEST_SKIP() << "only the scalar kernels are compiled in";
  for (Isa isa : vector_isas()) {
    double worst = 0;
    for (std::size_t n : kLengths) {
      // Offset by one float so that no load is aligned by accident.
      std::vector<float> a = random_vector(n + 1, &rng), b = random_vector(n + 1, &rng);
      const float ref = scalar::dot(a.data() + 1, b.data() + 1, n);
      const float got = linalg_kernels_for(isa).dot(a.data() + 1, b.data() + 1, n);
      const double scale = abs_dot(a.data() + 1, b.data() + 1, n);
      EXPECT_LE(std::fabs(got - ref), kRelTol * scale + 1e-30) << isa_name(isa) << " n=" << n;
      if (scale > 0) worst = std::max(worst, std::fabs(got - ref) / scale);
    }
    std::printf("dot %s: worst |simd-scalar| / sum|ab| = %.3g\n", isa_name(isa), worst);
  }
}

TEST(LinalgKernels, MatvecMatchesScalarOnEveryIsa) {
  std::mt19937 rng(11);
  if (vector_isas().empty()) GTEST_SKIP() << "only the scalar kernels are compiled in";
  struct Shape {
    std::size_t rows, cols, stride;
  };
  const Shape shapes[] = {{1, 1, 1},   {3, 5, 7},      {4, 8, 8},      {5, 9, 13},        {7, 17, 17},
                          {8, 63, 64}, {13, 255, 259}, {33, 756, 756}, {256, 2048, 2048}, {9, 3024, 3025}};
  for (Isa isa : vector_isas()) {
    double worst = 0;
    for (const Shape& s : shapes) {
      std::vector<float> A = random_vector(s.rows * s.stride, &rng), x = random_vector(s.cols, &rng);
      std::vector<float> ref(s.rows), got(s.rows, 12345.0f);
      scalar::matvec(A.data(), s.rows, s.cols, s.stride, x.data(), ref.data());
      linalg_kernels_for(isa).matvec(A.data(), s.rows, s.cols, s.stride, x.data(), got.data());
      for (std::size_t r = 0; r < s.rows; ++r) {
        const double scale = abs_dot(A.data() + r * s.stride, x.data(), s.cols);
        ASSERT_LE(std::fabs(got[r] - ref[r]), kRelTol * scale + 1e-30)
            << isa_name(isa) << " " << s.rows << "x" << s.cols << " row " << r;
        if (scale > 0) worst = std::max(worst, std::fabs(got[r] - ref[r]) / scale);
      }
    }
    std::printf("matvec %s: worst |simd-scalar| / sum|ax| = %.3g\n", isa_name(isa), worst);
  }
}

TEST(LinalgKernels, ScalarMatvecRowsAreDots) {
  std::mt19937 rng(3);
  std::vector<float> A = random_vector(6 * 10, &rng), x = random_vector(9, &rng), y(6);
  scalar::matvec(A.data(), 6, 9, 10, x.data(), y.data());
  for (int r = 0; r < 6; ++r) {
    double s = 0;
    for (int c = 0; c < 9; ++c) s += static_cast<double>(A[r * 10 + c]) * x[c];
    EXPECT_NEAR(y[r], s, 1e-5);
  }
}

TEST(LinalgKernels, ActiveTableFollowsForcedIsa) {
  const Isa saved = active_isa();
  ASSERT_TRUE(force_isa(Isa::Scalar));
  EXPECT_EQ(linalg_kernels().dot, scalar::dot);
  ASSERT_TRUE(force_isa(saved));
  EXPECT_EQ(linalg_kernels().dot, linalg_kernels_for(saved).dot);
}

}  // namespace
}  // namespace ubd
