#include "engine/pose/src_scores.h"

#include <cmath>
#include <cstring>

#include "simd/linalg_kernels.h"

namespace ubd {
namespace {

constexpr const char* kDecisionNames[kPoseDecisionCount] = {"share", "balanced", "residual", "residual-norm"};

// Large but finite, so that averaging two of them (mirror averaging) stays finite.
constexpr float kNoEvidence = -1e30f;

}  // namespace

const char* pose_decision_name(PoseDecision d) {
  const auto i = static_cast<std::uint32_t>(d);
  return i < kPoseDecisionCount ? kDecisionNames[i] : "?";
}

bool parse_pose_decision(const char* name, PoseDecision* out) {
  for (std::uint32_t i = 0; i < kPoseDecisionCount; ++i)
    if (std::strcmp(name, kDecisionNames[i]) == 0) {
      *out = static_cast<PoseDecision>(i);
      return true;
    }
  return false;
}

void src_class_scores(PoseDecision rule, const SrcScoreInputs& in, float* work, float* scores) {
  double l1 = 0;
  for (std::uint32_t i = 0; i < in.atoms; ++i) l1 += std::fabs(in.coeffs[i]);
  if (!(l1 > 0)) {
    for (int k = 0; k < kPoseClassCount; ++k) scores[k] = 0.0f;
    return;
  }
  if (rule == PoseDecision::kShare || rule == PoseDecision::kBalancedShare) {
    const double mean_size = static_cast<double>(in.atoms) / kPoseClassCount;
    for (int k = 0; k < kPoseClassCount; ++k) {
      double sum = 0;
      for (std::uint32_t i = in.ranges[k]; i < in.ranges[k + 1]; ++i) sum += in.coeffs[i];
      const std::uint32_t size = in.ranges[k + 1] - in.ranges[k];
      if (rule == PoseDecision::kBalancedShare) sum = size > 0 ? sum * mean_size / size : 0.0;
      scores[k] = static_cast<float>(sum / l1);
    }
    return;
  }
  const LinalgKernels& kern = linalg_kernels();
  for (int k = 0; k < kPoseClassCount; ++k) {
    const std::uint32_t begin = in.ranges[k], size = in.ranges[k + 1] - begin;
    if (size == 0) {
      scores[k] = kNoEvidence;
      continue;
    }
    // z = W_k a_k: the class's reconstruction of y in subspace coordinates.
    kern.matvec(in.subspace_atoms + begin, in.rank, size, in.atoms, in.coeffs + begin, work);
    const double zz = kern.dot(work, work, in.rank), yz = kern.dot(in.reduced, work, in.rank);
    const double residual = std::sqrt(std::fmax(static_cast<double>(in.query_norm2) - 2 * yz + zz, 0.0));
    if (rule == PoseDecision::kResidual) {
      scores[k] = static_cast<float>(-residual);
    } else {
      const double ak = std::sqrt(static_cast<double>(kern.dot(in.coeffs + begin, in.coeffs + begin, size)));
      // Clamped before the float conversion: a tiny ak could put the quotient beyond float range.
      scores[k] = ak > 0 ? static_cast<float>(std::fmax(-residual / ak, -1e30)) : kNoEvidence;
    }
  }
}

int src_label(const float* scores) {
  int best = 0;
  bool all_zero = true;
  for (int k = 0; k < kPoseClassCount; ++k) {
    all_zero = all_zero && scores[k] == 0.0f;
    if (scores[k] > scores[best]) best = k;
  }
  return all_zero ? static_cast<int>(PoseClass::S) : best;
}

}  // namespace ubd
