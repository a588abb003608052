// Offline SRC: the homotopy LASSO solution satisfies the LASSO optimality conditions, the
// factored pseudoinverse equals the minimum-norm solution, class scores follow the
// coefficients, and the accuracy metrics count as defined.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Dense>

#include "models/pose/pose_metrics.h"
#include "models/pose/src_classifier.h"

namespace ubd::pose {
namespace {

Eigen::MatrixXf random_unit_columns(int rows, int cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> n;
  Eigen::MatrixXf m(rows, cols);
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) m(i, j) = n(rng);
    m.col(j).normalize();
  }
  return m;
}

Dictionary random_dictionary(int dims, int per_class, unsigned seed) {
  const Eigen::MatrixXf f = random_unit_columns(dims, per_class * kPoseClassCount, seed);
  std::vector<int> labels;
  std::vector<std::size_t> all;
  for (int j = 0; j < f.cols(); ++j) {
    labels.push_back(j % kPoseClassCount);
    all.push_back(j);
  }
  return build_dictionary(f, labels, all);
}

TEST(Src, DictionaryIsSortedByClassWithRanges) {
  const Dictionary d = random_dictionary(10, 3, 1);
  EXPECT_EQ(d.size(), 24);
  for (int k = 0; k <= kPoseClassCount; ++k) EXPECT_EQ(d.ranges[k], 3 * k);
  for (int j = 0; j < d.size(); ++j) EXPECT_NEAR(d.atoms.col(j).norm(), 1.0f, 1e-5f);
}

TEST(Src, HomotopyMeetsTheLassoOptimalityConditions) {
  for (int dims : {20, 60}) {  // more atoms than dims, and fewer
    const Dictionary d = random_dictionary(dims, 5, 2 + dims);
    const Eigen::MatrixXf y = random_unit_columns(dims, 3, 99);
    LassoOptions opt;
    opt.lambda = 0.05;
    opt.max_active = 1000;
    opt.max_steps = 10000;
    const Eigen::MatrixXf a = solve_lasso(d, y, opt, 2);
    for (int q = 0; q < y.cols(); ++q) {
      // KKT: F^T (y - F a) = lambda sign(a) on the support, |.| <= lambda elsewhere.
      const Eigen::VectorXf corr = d.atoms.transpose() * (y.col(q) - d.atoms * a.col(q));
      int support = 0;
      for (int i = 0; i < d.size(); ++i) {
        if (a(i, q) != 0) {
          ++support;
          EXPECT_NEAR(corr(i), opt.lambda * (a(i, q) > 0 ? 1 : -1), 1e-4) << "dims " << dims << " atom " << i;
        } else {
          EXPECT_LE(std::fabs(corr(i)), opt.lambda + 1e-4) << "dims " << dims << " atom " << i;
        }
      }
      EXPECT_GT(support, 0);
    }
  }
}

TEST(Src, HomotopyRecoversASparseCombination) {
  const Dictionary d = random_dictionary(80, 6, 5);
  Eigen::VectorXf truth = Eigen::VectorXf::Zero(d.size());
  truth(3) = 0.8f;
  truth(17) = -0.5f;
  truth(40) = 0.3f;
  Eigen::MatrixXf y = d.atoms * truth;
  LassoOptions opt;
  opt.lambda = 1e-4;
  const Eigen::MatrixXf a = solve_lasso(d, y, opt, 1);
  EXPECT_LT((a.col(0) - truth).norm(), 1e-2);
}

TEST(Src, FactoredPseudoinverseIsTheMinimumNormSolution) {
  for (int dims : {15, 50}) {
    const Dictionary d = random_dictionary(dims, 4, 7 + dims);
    const PinvFactors f = pseudoinverse_factors(d, 0);
    const Eigen::MatrixXf y = random_unit_columns(dims, 2, 11);
    const Eigen::MatrixXf a = solve_pinv(f, y);
    const Eigen::MatrixXd ref =
        d.atoms.cast<double>().completeOrthogonalDecomposition().pseudoInverse() * y.cast<double>();
    EXPECT_LT((a.cast<double>() - ref).norm(), 1e-3 * ref.norm()) << dims;
    EXPECT_EQ(f.rank(), std::min(dims, d.size()));
  }
  const Dictionary d = random_dictionary(30, 4, 3);
  EXPECT_EQ(pseudoinverse_factors(d, 5).rank(), 5) << "truncated";
}

TEST(Src, ScoresAreClassSharesOfTheCoefficients) {
  const Dictionary d = random_dictionary(10, 2, 1);
  Eigen::VectorXf a = Eigen::VectorXf::Zero(d.size());
  a(d.ranges[2]) = 0.6f;      // E
  a(d.ranges[2] + 1) = 0.2f;  // E
  a(d.ranges[5]) = -0.2f;     // SW
  const SrcDecision r = src_decide(d, a.data());
  EXPECT_EQ(r.label, static_cast<int>(PoseClass::E));
  EXPECT_NEAR(r.scores[2], 0.8f, 1e-6f);
  EXPECT_NEAR(r.scores[5], -0.2f, 1e-6f);
  EXPECT_EQ(src_decide(d, Eigen::VectorXf::Zero(d.size()).eval().data()).label, static_cast<int>(PoseClass::S));
}

TEST(PoseMetrics, Acc1AndAcc2CountAsDefined) {
  // Truth N x4 (3 right, 1 as NE), E x2 (1 right, 1 as W).
  const std::vector<int> truth = {0, 0, 0, 0, 2, 2};
  const std::vector<int> pred = {0, 0, 0, 1, 2, 6};
  const Confusion c = confusion_matrix(truth, pred);
  EXPECT_EQ(c[0][1], 1);
  EXPECT_EQ(c[2][6], 1);
  EXPECT_NEAR(accuracy1(c), (0.75 + 0.5) / 2, 1e-12);
  EXPECT_NEAR(accuracy2(c), (1.0 + 0.5) / 2, 1e-12);  // NE is adjacent to N, W is not adjacent to E
  const Accuracies b = bootstrap_accuracies(truth, pred, 500);
  EXPECT_NEAR(b.acc1.value, accuracy1(c), 1e-12);
  EXPECT_LE(b.acc1.low, b.acc1.value);
  EXPECT_GE(b.acc1.high, b.acc1.value);
  EXPECT_LE(b.acc2.high, 1.0);
}

}  // namespace
}  // namespace ubd::pose
