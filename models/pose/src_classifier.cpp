#include "models/pose/src_classifier.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numeric>
#include <thread>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace ubd::pose {

Dictionary build_dictionary(const Eigen::MatrixXf& features, const std::vector<int>& labels,
                            const std::vector<std::size_t>& chosen) {
  std::vector<std::size_t> order = chosen;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return labels[a] < labels[b]; });
  Dictionary d;
  d.atoms.resize(features.rows(), static_cast<Eigen::Index>(order.size()));
  d.ranges.fill(0);
  for (std::size_t j = 0; j < order.size(); ++j) {
    d.atoms.col(static_cast<Eigen::Index>(j)) = features.col(static_cast<Eigen::Index>(order[j]));
    const float n = d.atoms.col(static_cast<Eigen::Index>(j)).norm();
    if (n > 0) d.atoms.col(static_cast<Eigen::Index>(j)) /= n;
    ++d.ranges[labels[order[j]] + 1];
  }
  for (int k = 0; k < kPoseClassCount; ++k) d.ranges[k + 1] += d.ranges[k];
  return d;
}

DictionarySvd dictionary_svd(const Dictionary& dict, double rel_tol) {
  const Eigen::MatrixXd F = dict.atoms.cast<double>();
  const bool wide = F.cols() >= F.rows();  // more atoms than dims: decompose F F^T (dims x dims)
  const Eigen::MatrixXd gram = wide ? Eigen::MatrixXd(F * F.transpose()) : Eigen::MatrixXd(F.transpose() * F);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram);
  const Eigen::VectorXd& ev = eig.eigenvalues();  // ascending: squared singular values
  const Eigen::Index m = ev.size();
  const double top = std::max(ev(m - 1), 0.0);
  // Eigenvalues are squared singular values, so the tolerance is squared too.
  Eigen::Index keep = 0;
  while (keep < m && ev(m - 1 - keep) > rel_tol * rel_tol * top) ++keep;
  DictionarySvd svd;
  Eigen::MatrixXd vecs(m, keep);  // kept eigenvectors, largest first
  svd.s.resize(keep);
  for (Eigen::Index i = 0; i < keep; ++i) {
    vecs.col(i) = eig.eigenvectors().col(m - 1 - i);
    svd.s(i) = std::sqrt(ev(m - 1 - i));
  }
  const Eigen::VectorXd inv_s = svd.s.cwiseInverse();
  if (wide) {
    // F F^T = U S^2 U^T  =>  V = F^T U S^-1.
    svd.u = vecs;
    svd.v = (F.transpose() * vecs) * inv_s.asDiagonal();
  } else {
    // F^T F = V S^2 V^T  =>  U = F V S^-1.
    svd.v = vecs;
    svd.u = (F * vecs) * inv_s.asDiagonal();
  }
  return svd;
}

PinvFactors src_factors(const DictionarySvd& svd, int max_rank, double ridge) {
  Eigen::Index keep = svd.s.size();
  if (max_rank > 0) keep = std::min<Eigen::Index>(keep, max_rank);
  const Eigen::VectorXd s = svd.s.head(keep);
  // Pseudoinverse: 1/s. Ridge: s / (s^2 + lambda), which damps the small singular directions
  // smoothly instead of cutting them off.
  const Eigen::VectorXd filter = ridge > 0 ? Eigen::VectorXd(s.array() / (s.array().square() + ridge))
                                           : Eigen::VectorXd(s.cwiseInverse());
  PinvFactors f;
  f.projection = svd.u.leftCols(keep).transpose().cast<float>();
  f.expansion = (svd.v.leftCols(keep) * filter.asDiagonal()).cast<float>();
  f.subspace_atoms = (s.asDiagonal() * svd.v.leftCols(keep).transpose()).cast<float>();
  f.ridge = ridge;
  return f;
}

PinvFactors pseudoinverse_factors(const Dictionary& dict, int max_rank, double rel_tol) {
  return src_factors(dictionary_svd(dict, rel_tol), max_rank, 0.0);
}

Eigen::MatrixXf solve_pinv(const PinvFactors& f, const Eigen::MatrixXf& queries) {
  return f.expansion * (f.projection * queries);
}

namespace {

// Homotopy for one query. gram = F^T F, corr = F^T y (both double). Returns coefficients.
// Invariant along the path: |corr_i| = lambda on the active set, <= lambda elsewhere.
Eigen::VectorXd lasso_homotopy(const Eigen::MatrixXd& gram, Eigen::VectorXd corr, const LassoOptions& opt) {
  const Eigen::Index n = gram.rows();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  if (n == 0) return x;
  Eigen::Index j0;
  double lambda = corr.cwiseAbs().maxCoeff(&j0);
  if (lambda <= opt.lambda) return x;

  std::vector<Eigen::Index> active{j0};
  std::vector<char> is_active(n, 0);
  is_active[j0] = 1;
  const int cap = std::max(1, opt.max_active);
  // Lower Cholesky factor of G_II, grown by one row per added atom, rebuilt when one leaves.
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(cap + 1, cap + 1);
  auto rebuild = [&]() {
    const Eigen::Index k = static_cast<Eigen::Index>(active.size());
    Eigen::MatrixXd gii(k, k);
    for (Eigen::Index a = 0; a < k; ++a)
      for (Eigen::Index b = 0; b < k; ++b) gii(a, b) = gram(active[a], active[b]);
    Eigen::LLT<Eigen::MatrixXd> llt(gii);
    if (llt.info() != Eigen::Success) return false;
    L.topLeftCorner(k, k) = llt.matrixL();
    return true;
  };
  auto append = [&](Eigen::Index j) {
    const Eigen::Index k = static_cast<Eigen::Index>(active.size());  // j not yet in active
    Eigen::VectorXd g(k);
    for (Eigen::Index a = 0; a < k; ++a) g(a) = gram(active[a], j);
    Eigen::VectorXd w = L.topLeftCorner(k, k).triangularView<Eigen::Lower>().solve(g);
    const double d2 = gram(j, j) - w.squaredNorm();
    if (d2 <= 1e-10) return false;  // j is (numerically) in the span of the active atoms
    L.block(k, 0, 1, k) = w.transpose();
    L(k, k) = std::sqrt(d2);
    return true;
  };
  L(0, 0) = std::sqrt(gram(j0, j0));

  constexpr double kTiny = 1e-12;
  for (int step = 0; step < opt.max_steps; ++step) {
    const Eigen::Index k = static_cast<Eigen::Index>(active.size());
    Eigen::VectorXd sign(k);
    for (Eigen::Index a = 0; a < k; ++a) sign(a) = corr(active[a]) >= 0 ? 1.0 : -1.0;
    const auto Lk = L.topLeftCorner(k, k);
    Eigen::VectorXd d = Lk.triangularView<Eigen::Lower>().solve(sign);
    d = Lk.transpose().triangularView<Eigen::Upper>().solve(d);
    // Change of every correlation per unit step: G_{:,I} d.
    Eigen::VectorXd slope = Eigen::VectorXd::Zero(n);
    for (Eigen::Index a = 0; a < k; ++a) slope.noalias() += gram.col(active[a]) * d(a);

    double gamma = lambda - opt.lambda;  // reaching the target ends the path
    Eigen::Index enter = -1, leave = -1;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (is_active[j]) continue;
      if (1 - slope(j) > kTiny) {
        const double g = (lambda - corr(j)) / (1 - slope(j));
        if (g > kTiny && g < gamma) gamma = g, enter = j, leave = -1;
      }
      if (1 + slope(j) > kTiny) {
        const double g = (lambda + corr(j)) / (1 + slope(j));
        if (g > kTiny && g < gamma) gamma = g, enter = j, leave = -1;
      }
    }
    for (Eigen::Index a = 0; a < k; ++a) {
      if (std::fabs(d(a)) < kTiny) continue;
      const double g = -x(active[a]) / d(a);
      if (g > kTiny && g < gamma) gamma = g, leave = a, enter = -1;
    }
    for (Eigen::Index a = 0; a < k; ++a) x(active[a]) += gamma * d(a);
    corr.noalias() -= gamma * slope;
    lambda -= gamma;
    if (enter < 0 && leave < 0) break;  // target lambda reached
    if (leave >= 0) {
      x(active[leave]) = 0;
      is_active[active[leave]] = 0;
      active.erase(active.begin() + leave);
      if (active.empty() || !rebuild()) break;
    } else {
      if (static_cast<int>(active.size()) >= cap) break;
      if (!append(enter)) {
        // Degenerate atom: leave it out of the path for good rather than stall.
        is_active[enter] = 1;
        continue;
      }
      active.push_back(enter);
      is_active[enter] = 1;
    }
  }
  return x;
}

}  // namespace

Eigen::MatrixXf solve_lasso(const Dictionary& dict, const Eigen::MatrixXf& queries, const LassoOptions& options,
                            int threads) {
  const Eigen::MatrixXf gram_f = dict.atoms.transpose() * dict.atoms;
  const Eigen::MatrixXd gram = gram_f.cast<double>();
  const Eigen::MatrixXd corr = (dict.atoms.transpose() * queries).cast<double>();
  Eigen::MatrixXf out(dict.atoms.cols(), queries.cols());
  std::atomic<Eigen::Index> next{0};
  auto worker = [&] {
    for (Eigen::Index q; (q = next++) < queries.cols();)
      out.col(q) = lasso_homotopy(gram, corr.col(q), options).cast<float>();
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return out;
}

SrcDecision src_decide(const Dictionary& dict, const float* a) {
  SrcDecision r;
  double l1 = 0;
  for (int i = 0; i < dict.size(); ++i) l1 += std::fabs(a[i]);
  double best = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < kPoseClassCount; ++k) {
    double s = 0;
    for (int i = dict.ranges[k]; i < dict.ranges[k + 1]; ++i) s += a[i];
    const double score = l1 > 0 ? s / l1 : 0.0;
    r.scores[k] = static_cast<float>(score);
    if (score > best) best = score, r.label = k;
  }
  if (l1 <= 0) r.label = static_cast<int>(PoseClass::S);  // same rule as the engine
  return r;
}

std::vector<int> src_labels(const Dictionary& dict, const Eigen::MatrixXf& coefficients) {
  std::vector<int> labels(coefficients.cols());
  for (Eigen::Index q = 0; q < coefficients.cols(); ++q) labels[q] = src_decide(dict, coefficients.col(q).data()).label;
  return labels;
}

}  // namespace ubd::pose

namespace ubd::pose {

std::vector<ClassScores> src_rule_scores(const Dictionary& dict, const PinvFactors& f, PoseDecision rule,
                                         const Eigen::MatrixXf& queries, const Eigen::MatrixXf* mirrored) {
  using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const RowMajor w = f.subspace_atoms;  // the engine's layout
  std::array<std::uint32_t, kPoseClassCount + 1> ranges{};
  for (int k = 0; k <= kPoseClassCount; ++k) ranges[k] = static_cast<std::uint32_t>(dict.ranges[k]);
  auto scores_of = [&](const Eigen::MatrixXf& q, std::vector<ClassScores>& out) {
    const Eigen::MatrixXf reduced = f.projection * q;
    const Eigen::MatrixXf coeffs = f.expansion * reduced;
    std::vector<float> work(static_cast<std::size_t>(f.rank()));
    out.resize(static_cast<std::size_t>(q.cols()));
    for (Eigen::Index j = 0; j < q.cols(); ++j) {
      SrcScoreInputs in;
      in.coeffs = coeffs.col(j).data();
      in.reduced = reduced.col(j).data();
      in.subspace_atoms = w.data();
      in.ranges = ranges.data();
      in.atoms = static_cast<std::uint32_t>(dict.size());
      in.rank = static_cast<std::uint32_t>(f.rank());
      in.query_norm2 = q.col(j).squaredNorm();
      src_class_scores(rule, in, work.data(), out[static_cast<std::size_t>(j)].data());
    }
  };
  std::vector<ClassScores> direct, flipped;
  scores_of(queries, direct);
  if (!mirrored) return direct;
  scores_of(*mirrored, flipped);
  for (std::size_t j = 0; j < direct.size(); ++j)
    for (int k = 0; k < kPoseClassCount; ++k) direct[j][k] = 0.5f * (direct[j][k] + flipped[j][mirrored_pose_class(k)]);
  return direct;
}

std::vector<int> src_rule_labels(const Dictionary& dict, const PinvFactors& f, PoseDecision rule,
                                 const Eigen::MatrixXf& queries, const Eigen::MatrixXf* mirrored) {
  const std::vector<ClassScores> scores = src_rule_scores(dict, f, rule, queries, mirrored);
  std::vector<int> labels(scores.size());
  for (std::size_t j = 0; j < scores.size(); ++j) labels[j] = src_label(scores[j].data());
  return labels;
}

}  // namespace ubd::pose
