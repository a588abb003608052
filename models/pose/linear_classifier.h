// Class-balanced linear pose classifier, trained offline with Eigen: score_k(y) = w_k . y + b_k,
// label = argmax. The engine runs it as one 8 x dims matrix-vector product
// (engine/pose/pose_model.h, solver kPoseSolverLinear).
//
// Training: ridge regression of one-hot class targets on the feature columns (a least-squares
// classifier), every training column weighted by c_i = n / (K n_k) for its class k (K classes
// present) so that each class carries the same total weight however many crops it has:
//   min_{W,b} sum_i c_i |W x_i + b - t_i|^2 + lambda' |W|_F^2,   lambda' = lambda * trace(C) / dims
// with C the class-weighted covariance of the columns; solved in closed form (Cholesky of the
// dims x dims system), b from the weighted means. lambda is relative to the mean feature
// variance, so it is comparable across feature sets.
//
// Everything the solution needs is in the per-class moments (count, sum, sum of outer products),
// so cross-validation trains a fold as "all columns minus the held-out ones" without revisiting
// the kept columns.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "engine/pose/pose_class.h"

namespace ubd::pose {

struct LinearModel {
  Eigen::MatrixXf weights;  // 8 x dims
  Eigen::VectorXf bias;     // 8
  double lambda = 0;        // the relative lambda it was trained with
};

struct ClassMoments {
  std::array<double, kPoseClassCount> count{};
  std::array<Eigen::VectorXd, kPoseClassCount> sum;    // dims
  std::array<Eigen::MatrixXf, kPoseClassCount> outer;  // dims x dims, lower triangle valid
  int dims = 0;
};

// Moments of the columns `idx` of `features` (labels[idx[j]] is the class).
ClassMoments class_moments(const Eigen::MatrixXf& features, const std::vector<int>& labels,
                           const std::vector<std::size_t>& idx);
// a - b (b's columns must be a subset of a's).
ClassMoments subtract_moments(const ClassMoments& a, const ClassMoments& b);

// One model per lambda (they share the covariance).
std::vector<LinearModel> solve_balanced_ridge(const ClassMoments& m, const std::vector<double>& lambdas);
std::vector<LinearModel> train_balanced_ridge(const Eigen::MatrixXf& features, const std::vector<int>& labels,
                                              const std::vector<std::size_t>& idx, const std::vector<double>& lambdas);

// Scores (8 x queries) of the query columns.
Eigen::MatrixXf linear_scores(const LinearModel& model, const Eigen::MatrixXf& queries);

}  // namespace ubd::pose
