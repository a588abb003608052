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
// Class score rho_k = sum of a over class k / |a|_1; prediction = argmax.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "engine/pose/pose_class.h"

namespace ubd::pose {

struct Dictionary {
  Eigen::MatrixXf atoms;                         // dims x n, columns sorted by class
  std::array<int, kPoseClassCount + 1> ranges{};  // class k owns columns [ranges[k], ranges[k+1])
  int size() const { return static_cast<int>(atoms.cols()); }
};

// Dictionary from the columns `chosen` of `features` (labels[i] is column i's class).
Dictionary build_dictionary(const Eigen::MatrixXf& features, const std::vector<int>& labels,
                            const std::vector<std::size_t>& chosen);

struct PinvFactors {
  Eigen::MatrixXf projection;  // C: r x dims
  Eigen::MatrixXf expansion;   // B: atoms x r
  int rank() const { return static_cast<int>(projection.rows()); }
};

// max_rank 0 keeps every singular value above rel_tol * the largest (the pseudoinverse to
// numerical precision); a positive max_rank keeps at most that many (truncated pinv).
PinvFactors pseudoinverse_factors(const Dictionary& dict, int max_rank, double rel_tol = 1e-4);

struct LassoOptions {
  double lambda = 0.01;   // absolute (queries are unit vectors)
  int max_active = 150;   // stop the path when this many atoms are active
  int max_steps = 600;    // path breakpoints
};

// Coefficients (atoms x queries). Pinv: B (C Y). Lasso: homotopy per query column, `threads` threads.
Eigen::MatrixXf solve_pinv(const PinvFactors& f, const Eigen::MatrixXf& queries);
Eigen::MatrixXf solve_lasso(const Dictionary& dict, const Eigen::MatrixXf& queries, const LassoOptions& options,
                            int threads);

struct SrcDecision {
  int label = static_cast<int>(PoseClass::S);
  std::array<float, kPoseClassCount> scores{};
};
SrcDecision src_decide(const Dictionary& dict, const float* coefficients);
std::vector<int> src_labels(const Dictionary& dict, const Eigen::MatrixXf& coefficients);

}  // namespace ubd::pose
