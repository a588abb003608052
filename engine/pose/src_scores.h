// Class scores of an SRC coefficient vector: the decision rules of the pose classifier.
//
// One implementation for the engine and the offline evaluation (models/pose/), so the rule
// that is measured is the rule that ships. Every score is "higher is better"; the label is
// the argmax (first on ties), and mirror averaging averages scores of mirrored classes.
//   kShare               rho_k = sum_{i in k} a_i / |a|_1 (Wright et al.'s SCI-style share; the
//                        rule of format version 1)
//   kBalancedShare       the share divided by the class's atom count, times the mean count
//                        (a big class no longer wins by having more columns)
//   kResidual            -||y - F delta_k(a)||_2, Wright et al.'s class-residual rule
//   kNormalisedResidual  -||y - F delta_k(a)||_2 / ||delta_k(a)||_2 (Zhang et al.'s CRC rule)
// The residual rules work in the r-dimensional subspace of the factorisation: with the
// orthonormal projection C = U_r^T (reduced = C y) and the atoms' coordinates there,
// W = U_r^T F (r x atoms), ||y - F_k a_k||^2 = |y|^2 - 2 reduced . (W_k a_k) + |W_k a_k|^2 for
// the rank-r dictionary F_r = U_r U_r^T F (exact when r is the dictionary's rank).
#pragma once

#include <cstdint>

#include "engine/pose/pose_class.h"

namespace ubd {

enum class PoseDecision : std::uint32_t { kShare = 0, kBalancedShare = 1, kResidual = 2, kNormalisedResidual = 3 };
constexpr std::uint32_t kPoseDecisionCount = 4;

inline bool pose_decision_needs_atoms(PoseDecision d) {
  return d == PoseDecision::kResidual || d == PoseDecision::kNormalisedResidual;
}
// "share", "balanced", "residual", "residual-norm"; "?" for an unknown value.
const char* pose_decision_name(PoseDecision d);
// Inverse of pose_decision_name; false when unknown.
bool parse_pose_decision(const char* name, PoseDecision* out);

struct SrcScoreInputs {
  const float* coeffs = nullptr;          // atoms: a
  const float* reduced = nullptr;         // rank: C y (residual rules)
  const float* subspace_atoms = nullptr;  // rank x atoms, row-major: W (residual rules)
  const std::uint32_t* ranges = nullptr;  // 9: class k owns atoms [ranges[k], ranges[k+1])
  std::uint32_t atoms = 0;
  std::uint32_t rank = 0;
  float query_norm2 = 1.0f;  // |y|^2 (1 for the unit feature vectors)
};

// Writes kPoseClassCount scores. `work` holds `rank` floats (residual rules). A zero
// coefficient vector (flat crop) gives all scores 0 under every rule. No allocation.
void src_class_scores(PoseDecision rule, const SrcScoreInputs& in, float* work, float* scores);

// Argmax of 8 scores (first on ties); S when every score is 0 (the zero-query convention).
int src_label(const float* scores);

}  // namespace ubd
