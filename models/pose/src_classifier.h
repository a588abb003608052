// Sparse-representation classification (Wright et al. 2009) offline, with Eigen.
//
// Dictionary F: dims x atoms, unit columns grouped by class. For a unit query y:
//  * l1 solver: the LASSO  min_a 1/2 |y - F a|^2 + lambda |a|_1, solved exactly by the
//    homotopy (LARS-LASSO) path from lambda_max = |F^T y|_inf down to lambda. Why homotopy:
//    it is exact (not an approximation like OMP), its cost grows with the number of nonzeros
//    (tens to a few hundred here) rather than with iterations to convergence (ADMM), and with
//    the Gram matrix G = F^T F precomputed once per dictionary each step costs O(atoms * active).
//    As lambda -> 0 it tends to the basis-pursuit solution of min |a|_1 s.t. F a = y.
//  * pseudoinverse: a = F^+ y, the minimum-L2-norm solution (the paper's second variant),
//    computed from the eigen-decomposition of the smaller Gram matrix and kept factored,
//    F^+ = B C (B: atoms x r, C: r x dims), optionally truncated to the r largest singular
//    values — exactly what the engine's pose blob stores.
//  * ridge (collaborative representation, Zhang et al. 2011): a = (F^T F + lambda I)^-1 F^T y,
//    "SRC without the l1": the same factored form with the filter s / (s^2 + lambda) in place
//    of 1 / s, optionally truncated too. With the thin SVD F = U S V^T: C = U_r^T (orthonormal
//    rows) and B = V_r diag(filter(s)); W = U_r^T F = S_r V_r^T are the atoms' coordinates in
//    the subspace (what the residual decision rules need, engine/pose/src_scores.h).
// Class scores: engine/pose/src_scores.h (the same code as the engine's).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "engine/pose/pose_class.h"
#include "engine/pose/src_scores.h"

namespace ubd::pose {

struct Dictionary {
  Eigen::MatrixXf atoms;                          // dims x n, columns sorted by class
  std::array<int, kPoseClassCount + 1> ranges{};  // class k owns columns [ranges[k], ranges[k+1])
  int size() const { return static_cast<int>(atoms.cols()); }
};

// Dictionary from the columns `chosen` of `features` (labels[i] is column i's class).
Dictionary build_dictionary(const Eigen::MatrixXf& features, const std::vector<int>& labels,
                            const std::vector<std::size_t>& chosen);

struct PinvFactors {
  Eigen::MatrixXf projection;      // C = U_r^T: r x dims
  Eigen::MatrixXf expansion;       // B = V_r diag(filter(s)): atoms x r
  Eigen::MatrixXf subspace_atoms;  // W = S_r V_r^T: r x atoms
  double ridge = 0;                // lambda of the filter (0: pseudoinverse)
  int rank() const { return static_cast<int>(projection.rows()); }
};

// Thin SVD of the dictionary, singular values above rel_tol * the largest, largest first.
// Computed once per dictionary; every (rank, lambda) factorisation is then cheap.
struct DictionarySvd {
  Eigen::MatrixXd u;  // dims x m
  Eigen::MatrixXd v;  // atoms x m
  Eigen::VectorXd s;  // m
};
DictionarySvd dictionary_svd(const Dictionary& dict, double rel_tol = 1e-4);

// max_rank 0 keeps every singular value of the SVD; a positive max_rank keeps at most that
// many (truncation). ridge 0: the (truncated) pseudoinverse; > 0: the ridge filter.
PinvFactors src_factors(const DictionarySvd& svd, int max_rank, double ridge);
PinvFactors pseudoinverse_factors(const Dictionary& dict, int max_rank, double rel_tol = 1e-4);

struct LassoOptions {
  double lambda = 0.01;  // absolute (queries are unit vectors)
  int max_active = 150;  // stop the path when this many atoms are active
  int max_steps = 600;   // path breakpoints
};

// Coefficients (atoms x queries). Pinv: B (C Y). Lasso: homotopy per query column, `threads` threads.
Eigen::MatrixXf solve_pinv(const PinvFactors& f, const Eigen::MatrixXf& queries);
Eigen::MatrixXf solve_lasso(const Dictionary& dict, const Eigen::MatrixXf& queries, const LassoOptions& options,
                            int threads);

struct SrcDecision {
  int label = static_cast<int>(PoseClass::S);
  std::array<float, kPoseClassCount> scores{};
};
// The coefficient-share rule (no factors needed).
SrcDecision src_decide(const Dictionary& dict, const float* coefficients);
std::vector<int> src_labels(const Dictionary& dict, const Eigen::MatrixXf& coefficients);

// Any rule of engine/pose/src_scores.h for the query columns `queries` (unit vectors) with
// the factorisation `f`; with `mirrored` (same size as queries: the flipped crops' features)
// the scores of mirrored classes are averaged as the engine does. Scores per query, or labels.
using ClassScores = std::array<float, kPoseClassCount>;
std::vector<ClassScores> src_rule_scores(const Dictionary& dict, const PinvFactors& f, PoseDecision rule,
                                         const Eigen::MatrixXf& queries, const Eigen::MatrixXf* mirrored);
std::vector<int> src_rule_labels(const Dictionary& dict, const PinvFactors& f, PoseDecision rule,
                                 const Eigen::MatrixXf& queries, const Eigen::MatrixXf* mirrored);

}  // namespace ubd::pose
