// View of a pose-classifier blob (model kind blob::kKindPoseClassifier), used in place.
// Sections (models/format/POSE_BLOB.md is the spec):
//   kPoseSectionParams      1 x PoseModelParams
//   kPoseSectionProjection  rank x dims floats, row-major: C
//   kPoseSectionExpansion   atoms x rank floats, row-major: B
//   kPoseSectionClassRanges 9 x u32: atoms of class k are [ranges[k], ranges[k+1])
//   kPoseSectionSubspaceAtoms rank x atoms floats, row-major: W (residual decision rules only)
//   kPoseSectionLinearWeights 8 x dims floats, row-major (linear solver only)
//   kPoseSectionLinearBias    8 floats (linear solver only)
// The blob's solver says which classifier it holds:
//   kPoseSolverPinv (SRC): sections 2-4 (and 5), as below;
//   kPoseSolverLinear: class score_k = w_k . y + b_k (sections 6 and 7 only; atoms = rank = 0,
//   decision = share, unused), a class-balanced linear model trained offline.
// The SRC coefficients of a query y (the L2-normalised feature vector) are a = B (C y):
// B C is the pseudoinverse of the dictionary F (minimum-norm solution of F a = y), stored
// factored as V_r S_r^-1 and U_r^T of F's SVD; with rank < min(dims, atoms) it is the
// truncated (regularised) pseudoinverse; with ridge > 0 the filter is s / (s^2 + ridge)
// instead of 1/s (collaborative representation). Class scores by the blob's decision rule
// (engine/pose/src_scores.h); with mirror_average, the flipped crop is classified too and
// score_k is the mean of score_k(crop) and score_mirror(k)(flipped crop) (the dictionary holds
// mirrored crops, so this only enforces the left-right symmetry the model should have anyway).
#pragma once

#include <cstddef>
#include <cstdint>

#include "engine/blob/blob_reader.h"
#include "engine/core/status.h"
#include "engine/pose/pose_class.h"
#include "engine/pose/pose_feature_set.h"
#include "engine/pose/src_scores.h"

namespace ubd {

constexpr std::uint32_t kPoseSectionParams = 1;
constexpr std::uint32_t kPoseSectionProjection = 2;
constexpr std::uint32_t kPoseSectionExpansion = 3;
constexpr std::uint32_t kPoseSectionClassRanges = 4;
constexpr std::uint32_t kPoseSectionSubspaceAtoms = 5;
constexpr std::uint32_t kPoseSectionLinearWeights = 6;
constexpr std::uint32_t kPoseSectionLinearBias = 7;

constexpr std::uint32_t kPoseSolverPinv = 1;    // SRC, factored pseudoinverse / ridge
constexpr std::uint32_t kPoseSolverLinear = 2;  // one linear score per class
constexpr std::uint32_t kPoseMaxDims = 1u << 16;
constexpr std::uint32_t kPoseMaxAtoms = 1u << 20;

struct PoseModelParams {
  std::uint32_t feature_kind;    // PoseFeatureKind
  std::uint32_t multiscale;      // 0 or 1
  std::uint32_t dims;            // feature length; must equal pose_feature_dims()
  std::uint32_t class_count;     // 8
  std::uint32_t atoms;           // dictionary columns (0 with the linear solver)
  std::uint32_t rank;            // rows of the projection C (0 with the linear solver)
  std::uint32_t solver;          // kPoseSolverPinv or kPoseSolverLinear
  std::uint32_t crop_size;       // 64
  std::uint32_t shrink;          // 4 (ACF kinds)
  std::uint32_t lbp_riu2;        // 1: LBP channel is the riu2 code / 9 (P=8, R=1) as in channel_config.h
  float norm_const;              // gradient magnitude normalisation constant (0.005)
  std::uint32_t norm_radius;     // its triangle radius (5)
  std::uint32_t mirror_average;  // 1: also classify the flipped crop, average scores of mirrored classes
  std::uint32_t decision;        // PoseDecision (0 = share, the rule of blobs written before it existed)
  float ridge;                   // lambda of the ridge filter (0: pseudoinverse); how B (or the linear model) was made
  float luv_weight;              // > 0: the features carry the LUV block with this weight (0: grey only)
};
static_assert(sizeof(PoseModelParams) == 64, "params layout");

class PoseModel {
 public:
  // Validates the blob and every pose section; kBadModel with error() on failure.
  Status open(const void* data, std::size_t size);
  const char* solver_name() const;  // "src-pinv" or "linear" (valid models)

  bool valid() const { return params_ != nullptr; }
  const char* error() const { return reader_.error(); }
  const PoseModelParams& params() const { return *params_; }
  PoseFeatureSpec feature_spec() const {
    return PoseFeatureSpec{static_cast<PoseFeatureKind>(params_->feature_kind), params_->multiscale != 0,
                           params_->luv_weight};
  }
  const float* projection() const { return projection_; }
  const float* expansion() const { return expansion_; }
  const std::uint32_t* class_ranges() const { return class_ranges_; }
  PoseDecision decision() const { return static_cast<PoseDecision>(params_->decision); }
  // W (rank x atoms, row-major); null unless the decision rule needs it.
  const float* subspace_atoms() const { return subspace_atoms_; }
  bool linear() const { return params_->solver == kPoseSolverLinear; }
  // Linear solver: weights (8 x dims, row-major) and bias (8); null otherwise.
  const float* linear_weights() const { return linear_weights_; }
  const float* linear_bias() const { return linear_bias_; }

 private:
  // The factors' orthogonality (see open()); columns of B beyond kPoseMaxRankChecked unchecked.
  static constexpr std::size_t kPoseMaxRankChecked = 512;
  Status check_factors(const PoseModelParams& p, const float* proj, const float* expa);
  Status open_linear(const PoseModelParams* p);

  BlobReader reader_;
  const PoseModelParams* params_ = nullptr;
  const float* projection_ = nullptr;
  const float* expansion_ = nullptr;
  const std::uint32_t* class_ranges_ = nullptr;
  const float* subspace_atoms_ = nullptr;
  const float* linear_weights_ = nullptr;
  const float* linear_bias_ = nullptr;
};

}  // namespace ubd
