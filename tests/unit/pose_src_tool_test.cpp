// Offline SRC: the homotopy LASSO solution satisfies the LASSO optimality conditions, the
// factored pseudoinverse equals the minimum-norm solution, the ridge factors the regularised
// least-squares solution, class scores follow the coefficients under every decision rule
// (the residual rules equal the residuals computed with the whole dictionary), and the
// accuracy metrics count as defined.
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
    const Eigen::MatrixXd ref = d.atoms.cast<double>().completeOrthogonalDecomposition().pseudoInverse() *
                                y.cast<double>();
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

TEST(Src, RidgeFactorsAreTheRegularisedLeastSquaresSolution) {
  for (int dims : {15, 50}) {  // fewer dims than atoms, and more
    const Dictionary d = random_dictionary(dims, 4, 21 + dims);
    const Eigen::MatrixXf y = random_unit_columns(dims, 3, 5);
    for (double lambda : {0.01, 0.5}) {
      const PinvFactors f = src_factors(dictionary_svd(d), 0, lambda);
      const Eigen::MatrixXd F = d.atoms.cast<double>();
      const Eigen::MatrixXd ref = (F.transpose() * F + lambda * Eigen::MatrixXd::Identity(F.cols(), F.cols()))
                                      .ldlt()
                                      .solve(F.transpose() * y.cast<double>());
      EXPECT_LT((solve_pinv(f, y).cast<double>() - ref).norm(), 1e-3 * ref.norm()) << dims << " " << lambda;
      EXPECT_EQ(f.ridge, lambda);
      // C has orthonormal rows (the residual rules rely on it) and W = C F.
      const Eigen::MatrixXf cct = f.projection * f.projection.transpose();
      EXPECT_LT((cct - Eigen::MatrixXf::Identity(f.rank(), f.rank())).norm(), 1e-4);
      EXPECT_LT((f.projection * d.atoms - f.subspace_atoms).norm(), 1e-4 * f.subspace_atoms.norm());
    }
  }
}

// Scores of one query by the engine's rule code, from offline factors.
std::array<float, kPoseClassCount> rule_scores(const Dictionary& d, const PinvFactors& f, PoseDecision rule,
                                               const Eigen::VectorXf& y) {
  const Eigen::VectorXf reduced = f.projection * y, a = f.expansion * reduced;
  const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> w = f.subspace_atoms;
  std::array<std::uint32_t, kPoseClassCount + 1> ranges{};
  for (int k = 0; k <= kPoseClassCount; ++k) ranges[k] = static_cast<std::uint32_t>(d.ranges[k]);
  SrcScoreInputs in;
  in.coeffs = a.data();
  in.reduced = reduced.data();
  in.subspace_atoms = w.data();
  in.ranges = ranges.data();
  in.atoms = static_cast<std::uint32_t>(d.size());
  in.rank = static_cast<std::uint32_t>(f.rank());
  in.query_norm2 = y.squaredNorm();
  std::vector<float> work(f.rank());
  std::array<float, kPoseClassCount> s{};
  src_class_scores(rule, in, work.data(), s.data());
  return s;
}

TEST(Src, ResidualRulesEqualTheDictionaryResiduals) {
  // More dims than atoms: at full rank the subspace holds every class reconstruction exactly.
  const Dictionary d = random_dictionary(60, 4, 31);
  const PinvFactors f = src_factors(dictionary_svd(d), 0, 0.05);
  const Eigen::VectorXf y = random_unit_columns(60, 1, 8).col(0);
  const Eigen::VectorXf a = f.expansion * (f.projection * y);
  const auto res = rule_scores(d, f, PoseDecision::kResidual, y);
  const auto norm = rule_scores(d, f, PoseDecision::kNormalisedResidual, y);
  for (int k = 0; k < kPoseClassCount; ++k) {
    const int b = d.ranges[k], n = d.ranges[k + 1] - b;
    const Eigen::VectorXf ak = a.segment(b, n);
    const double r = (y - d.atoms.middleCols(b, n) * ak).norm();
    EXPECT_NEAR(res[k], -r, 1e-4) << k;
    EXPECT_NEAR(norm[k], -r / ak.norm(), 1e-3 * r / ak.norm()) << k;
  }
  // The query built from class-3 atoms only is best explained by class 3.
  Eigen::VectorXf q = d.atoms.col(d.ranges[3]) + 0.5f * d.atoms.col(d.ranges[3] + 1);
  q.normalize();
  const PinvFactors exact = src_factors(dictionary_svd(d), 0, 1e-6);
  for (PoseDecision rule : {PoseDecision::kShare, PoseDecision::kBalancedShare, PoseDecision::kResidual,
                            PoseDecision::kNormalisedResidual}) {
    const auto s = rule_scores(d, exact, rule, q);
    EXPECT_EQ(src_label(s.data()), 3) << pose_decision_name(rule);
  }
}

TEST(Src, BalancedShareDividesByClassSizeAndZeroQueriesScoreZero) {
  // Classes of 1 and 3 atoms: the same coefficient sum counts 3x more for the small class.
  Eigen::MatrixXf f = random_unit_columns(12, 4, 2);
  const Dictionary d = build_dictionary(f, {0, 1, 1, 1}, {0, 1, 2, 3});
  Eigen::VectorXf a = Eigen::VectorXf::Zero(4);
  a(0) = 0.3f;                            // N, 1 atom
  a(1) = 0.1f, a(2) = 0.1f, a(3) = 0.1f;  // NE, 3 atoms
  std::array<std::uint32_t, kPoseClassCount + 1> ranges{};
  for (int k = 0; k <= kPoseClassCount; ++k) ranges[k] = static_cast<std::uint32_t>(d.ranges[k]);
  SrcScoreInputs in;
  in.coeffs = a.data();
  in.ranges = ranges.data();
  in.atoms = 4;
  float share[kPoseClassCount], balanced[kPoseClassCount];
  src_class_scores(PoseDecision::kShare, in, nullptr, share);
  src_class_scores(PoseDecision::kBalancedShare, in, nullptr, balanced);
  EXPECT_NEAR(share[0], 0.5f, 1e-6f);
  EXPECT_NEAR(share[1], 0.5f, 1e-6f);
  EXPECT_NEAR(balanced[0], 0.5f * 0.5f, 1e-6f);  // mean class size 4/8 = 0.5
  EXPECT_NEAR(balanced[1], 0.5f * 0.5f / 3, 1e-6f);
  a.setZero();
  for (PoseDecision rule : {PoseDecision::kShare, PoseDecision::kResidual, PoseDecision::kNormalisedResidual}) {
    float s[kPoseClassCount];
    src_class_scores(rule, in, nullptr, s);
    for (float v : s) EXPECT_EQ(v, 0.0f) << pose_decision_name(rule);
    EXPECT_EQ(src_label(s), static_cast<int>(PoseClass::S));
  }
  PoseDecision back;
  for (std::uint32_t i = 0; i < kPoseDecisionCount; ++i) {
    ASSERT_TRUE(parse_pose_decision(pose_decision_name(static_cast<PoseDecision>(i)), &back));
    EXPECT_EQ(static_cast<std::uint32_t>(back), i);
  }
  EXPECT_FALSE(parse_pose_decision("argmax", &back));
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
