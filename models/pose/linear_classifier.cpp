#include "models/pose/linear_classifier.h"

#include <Eigen/Cholesky>

namespace ubd::pose {

ClassMoments class_moments(const Eigen::MatrixXf& f, const std::vector<int>& labels,
                           const std::vector<std::size_t>& idx) {
  ClassMoments m;
  m.dims = static_cast<int>(f.rows());
  std::array<std::vector<std::size_t>, kPoseClassCount> members;
  for (std::size_t i : idx) members[labels[i]].push_back(i);
  for (int k = 0; k < kPoseClassCount; ++k) {
    Eigen::MatrixXf cols(f.rows(), static_cast<Eigen::Index>(members[k].size()));
    for (std::size_t j = 0; j < members[k].size(); ++j) cols.col(static_cast<Eigen::Index>(j)) = f.col(members[k][j]);
    m.count[k] = static_cast<double>(members[k].size());
    m.sum[k] = cols.cast<double>().rowwise().sum();
    m.outer[k] = Eigen::MatrixXf::Zero(f.rows(), f.rows());
    if (cols.cols() > 0) m.outer[k].selfadjointView<Eigen::Lower>().rankUpdate(cols);
  }
  return m;
}

ClassMoments subtract_moments(const ClassMoments& a, const ClassMoments& b) {
  ClassMoments d;
  d.dims = a.dims;
  for (int k = 0; k < kPoseClassCount; ++k) {
    d.count[k] = a.count[k] - b.count[k];
    d.sum[k] = a.sum[k] - b.sum[k];
    d.outer[k] = a.outer[k] - b.outer[k];
  }
  return d;
}

std::vector<LinearModel> solve_balanced_ridge(const ClassMoments& m, const std::vector<double>& lambdas) {
  const Eigen::Index dims = m.dims;
  double n = 0;
  int present = 0;
  for (int k = 0; k < kPoseClassCount; ++k) {
    n += m.count[k];
    present += m.count[k] > 0.5;
  }
  std::array<double, kPoseClassCount> w{};  // weight of one column of class k
  double wsum = 0;
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(dims);
  for (int k = 0; k < kPoseClassCount; ++k) {
    if (m.count[k] < 0.5) continue;
    w[k] = n / (present * m.count[k]);
    wsum += w[k] * m.count[k];
    mean += w[k] * m.sum[k];
  }
  mean /= wsum;
  // C = sum_k w_k S_k - wsum mu mu^T; cross_k = w_k m_k - wsum tbar_k mu, tbar_k = w_k n_k / wsum.
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(dims, dims);
  for (int k = 0; k < kPoseClassCount; ++k)
    if (m.count[k] > 0.5) c.triangularView<Eigen::Lower>() += w[k] * m.outer[k].cast<double>();
  c.triangularView<Eigen::Lower>() -= wsum * mean * mean.transpose();
  c.triangularView<Eigen::StrictlyUpper>() = c.transpose();
  Eigen::MatrixXd cross(dims, kPoseClassCount);
  Eigen::VectorXd tmean(kPoseClassCount);
  for (int k = 0; k < kPoseClassCount; ++k) {
    tmean(k) = w[k] * m.count[k] / wsum;
    cross.col(k) = (m.count[k] > 0.5 ? Eigen::VectorXd(w[k] * m.sum[k]) : Eigen::VectorXd::Zero(dims)) -
                   wsum * tmean(k) * mean;
  }
  const double scale = c.trace() / static_cast<double>(dims);
  std::vector<LinearModel> out;
  for (double lambda : lambdas) {
    Eigen::MatrixXd a = c;
    a.diagonal().array() += lambda * scale;
    const Eigen::MatrixXd wt = a.llt().solve(cross);  // dims x 8
    LinearModel model;
    model.weights = wt.transpose().cast<float>();
    model.bias = (tmean - wt.transpose() * mean).cast<float>();
    model.lambda = lambda;
    out.push_back(std::move(model));
  }
  return out;
}

std::vector<LinearModel> train_balanced_ridge(const Eigen::MatrixXf& features, const std::vector<int>& labels,
                                              const std::vector<std::size_t>& idx, const std::vector<double>& lambdas) {
  return solve_balanced_ridge(class_moments(features, labels, idx), lambdas);
}

Eigen::MatrixXf linear_scores(const LinearModel& model, const Eigen::MatrixXf& queries) {
  Eigen::MatrixXf s = model.weights * queries;
  s.colwise() += model.bias;
  return s;
}

}  // namespace ubd::pose
