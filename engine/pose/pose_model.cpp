#include "engine/pose/pose_model.h"

#include <cmath>

namespace ubd {

namespace {
constexpr double kOrthoTolerance = 1e-5;
}  // namespace

Status PoseModel::check_factors(const PoseModelParams& p, const float* proj, const float* expa) {
  const std::size_t rank = p.rank, dims = p.dims, atoms = p.atoms;
  // Pairwise checks for the first kPoseMaxRankChecked rows/columns (a bounded cost at load:
  // ~20 ms for the shipped rank 100), norms for all.
  const std::size_t checked = rank < kPoseMaxRankChecked ? rank : kPoseMaxRankChecked;
  for (std::size_t i = 0; i < rank; ++i) {
    const float* ci = proj + i * dims;
    for (std::size_t j = i; j < (i < checked ? checked : i + 1); ++j) {
      const float* cj = proj + j * dims;
      double dot = 0;
      for (std::size_t k = 0; k < dims; ++k) dot += static_cast<double>(ci[k]) * cj[k];
      const double want = i == j ? 1.0 : 0.0;
      if (!(std::fabs(dot - want) <= kOrthoTolerance))
        return reader_.fail("pose projection: rows %zu and %zu are not orthonormal (dot %.3g)", i, j, dot);
    }
  }
  // Column norms of B first, then their pairwise cosines.
  double norms[kPoseMaxRankChecked];
  for (std::size_t i = 0; i < checked; ++i) {
    double n2 = 0;
    for (std::size_t a = 0; a < atoms; ++a) n2 += static_cast<double>(expa[a * rank + i]) * expa[a * rank + i];
    if (!(n2 > 0)) return reader_.fail("pose expansion: column %zu is zero", i);
    norms[i] = std::sqrt(n2);
  }
  for (std::size_t i = 0; i < checked; ++i)
    for (std::size_t j = i + 1; j < checked; ++j) {
      double dot = 0;
      for (std::size_t a = 0; a < atoms; ++a) dot += static_cast<double>(expa[a * rank + i]) * expa[a * rank + j];
      const double cosine = dot / (norms[i] * norms[j]);
      if (!(std::fabs(cosine) <= kOrthoTolerance))
        return reader_.fail("pose expansion: columns %zu and %zu are not orthogonal (cosine %.3g)", i, j, cosine);
    }
  return Status::kOk;
}

Status PoseModel::open(const void* data, std::size_t size) {
  params_ = nullptr;
  Status s = reader_.open(data, size, blob::kKindPoseClassifier);
  if (s != Status::kOk) return s;

  const PoseModelParams* p = nullptr;
  std::size_t n = 0;
  if ((s = reader_.section_array(kPoseSectionParams, &p, &n)) != Status::kOk) return s;
  if (n != 1) return reader_.fail("pose params: %zu records, expected 1", n);
  if (p->feature_kind >= static_cast<std::uint32_t>(kPoseFeatureKindCount))
    return reader_.fail("pose params: unknown feature kind %u", p->feature_kind);
  if (p->multiscale > 1) return reader_.fail("pose params: multiscale flag %u", p->multiscale);
  if (!(std::isfinite(p->luv_weight) && p->luv_weight >= 0 && p->luv_weight < 1e6f))
    return reader_.fail("pose params: LUV weight must be finite, >= 0 and < 1e6");
  const PoseFeatureSpec spec{static_cast<PoseFeatureKind>(p->feature_kind), p->multiscale != 0, p->luv_weight};
  if (!pose_feature_spec_valid(spec)) return reader_.fail("pose params: HOG has no multiscale or colour variant");
  if (p->dims != static_cast<std::uint32_t>(pose_feature_dims(spec)))
    return reader_.fail("pose params: %u dims, feature set %s has %d", p->dims, pose_feature_name(spec),
                        pose_feature_dims(spec));
  if (p->class_count != kPoseClassCount) return reader_.fail("pose params: %u classes, expected 8", p->class_count);
  if (p->solver != kPoseSolverPinv && p->solver != kPoseSolverLinear)
    return reader_.fail("pose params: unknown solver %u", p->solver);
  if (p->crop_size != kPoseCropSize) return reader_.fail("pose params: crop size %u, expected 64", p->crop_size);
  if (spec.kind != PoseFeatureKind::kHog) {
    // The engine computes these channels with its fixed pose configuration: a blob trained
    // with other constants would be silently wrong, so it is refused.
    const ChannelConfig cfg = pose_channel_config(spec.kind);
    if (p->shrink != static_cast<std::uint32_t>(cfg.shrink)) return reader_.fail("pose params: shrink %u", p->shrink);
    if (p->norm_radius != static_cast<std::uint32_t>(cfg.norm_radius) ||
        !(std::fabs(p->norm_const - cfg.norm_const) < 1e-7f))
      return reader_.fail("pose params: magnitude normalisation differs from the engine's");
    if (cfg.lbp && p->lbp_riu2 != 1) return reader_.fail("pose params: unknown LBP definition %u", p->lbp_riu2);
  }
  if (p->mirror_average > 1) return reader_.fail("pose params: mirror_average flag %u", p->mirror_average);
  if (p->decision >= kPoseDecisionCount) return reader_.fail("pose params: unknown decision rule %u", p->decision);
  if (!(std::isfinite(p->ridge) && p->ridge >= 0)) return reader_.fail("pose params: ridge must be finite and >= 0");
  if (p->solver == kPoseSolverLinear) return open_linear(p);
  if (p->atoms == 0 || p->atoms > kPoseMaxAtoms) return reader_.fail("pose params: %u atoms", p->atoms);
  if (p->rank == 0 || p->rank > p->atoms || p->rank > p->dims)
    return reader_.fail("pose params: rank %u outside [1, min(atoms %u, dims %u)]", p->rank, p->atoms, p->dims);

  const float* proj = nullptr;
  if ((s = reader_.section_array(kPoseSectionProjection, &proj, &n)) != Status::kOk) return s;
  if (n != static_cast<std::size_t>(p->rank) * p->dims)
    return reader_.fail("pose projection: %zu floats, expected rank*dims = %zu", n,
                        static_cast<std::size_t>(p->rank) * p->dims);
  const float* expa = nullptr;
  if ((s = reader_.section_array(kPoseSectionExpansion, &expa, &n)) != Status::kOk) return s;
  if (n != static_cast<std::size_t>(p->atoms) * p->rank)
    return reader_.fail("pose expansion: %zu floats, expected atoms*rank = %zu", n,
                        static_cast<std::size_t>(p->atoms) * p->rank);
  const std::uint32_t* ranges = nullptr;
  if ((s = reader_.section_array(kPoseSectionClassRanges, &ranges, &n)) != Status::kOk) return s;
  if (n != kPoseClassCount + 1) return reader_.fail("pose class ranges: %zu entries, expected 9", n);
  if (ranges[0] != 0 || ranges[kPoseClassCount] != p->atoms)
    return reader_.fail("pose class ranges must run from 0 to atoms (%u)", p->atoms);
  for (int k = 0; k < kPoseClassCount; ++k)
    if (ranges[k + 1] < ranges[k]) return reader_.fail("pose class ranges decrease at class %d", k);
  const float* subspace = nullptr;
  const bool needs_atoms = pose_decision_needs_atoms(static_cast<PoseDecision>(p->decision));
  if (needs_atoms) {
    if ((s = reader_.section_array(kPoseSectionSubspaceAtoms, &subspace, &n)) != Status::kOk) return s;
    if (n != static_cast<std::size_t>(p->rank) * p->atoms)
      return reader_.fail("pose subspace atoms: %zu floats, expected rank*atoms = %zu", n,
                          static_cast<std::size_t>(p->rank) * p->atoms);
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(subspace[i])) return reader_.fail("pose subspace atoms: non-finite value at %zu", i);
  }
  // Non-finite weights would turn every score into NaN: check once here, never at run time.
  for (std::size_t i = 0; i < static_cast<std::size_t>(p->rank) * p->dims; ++i)
    if (!std::isfinite(proj[i])) return reader_.fail("pose projection: non-finite value at %zu", i);
  for (std::size_t i = 0; i < static_cast<std::size_t>(p->atoms) * p->rank; ++i)
    if (!std::isfinite(expa[i])) return reader_.fail("pose expansion: non-finite value at %zu", i);

  for (int k = 0; k < kPoseClassCount; ++k)
    if (ranges[k + 1] == ranges[k]) return reader_.fail("pose class ranges: class %s has no atom", pose_class_name(k));
  // Past the CRC (a blob re-sealed after a change): C = U_r^T has orthonormal rows and
  // B = V_r diag(f(s)) orthogonal columns, to ~1e-8 in every blob the trainer writes; a changed
  // weight that matters breaks this.
  if ((s = check_factors(*p, proj, expa)) != Status::kOk) return s;

  params_ = p;
  projection_ = proj;
  expansion_ = expa;
  class_ranges_ = ranges;
  subspace_atoms_ = subspace;
  linear_weights_ = linear_bias_ = nullptr;
  return Status::kOk;
}

Status PoseModel::open_linear(const PoseModelParams* p) {
  if (p->atoms != 0 || p->rank != 0)
    return reader_.fail("pose params: linear solver with atoms %u / rank %u (must be 0)", p->atoms, p->rank);
  if (p->decision != static_cast<std::uint32_t>(PoseDecision::kShare))
    return reader_.fail("pose params: linear solver with decision rule %u (must be 0)", p->decision);
  for (std::uint32_t id :
       {kPoseSectionProjection, kPoseSectionExpansion, kPoseSectionClassRanges, kPoseSectionSubspaceAtoms})
    if (BlobSection unused; reader_.find(id, &unused))
      return reader_.fail("pose linear model: unexpected SRC section %u", id);
  const float* weights = nullptr;
  std::size_t n = 0;
  Status s;
  if ((s = reader_.section_array(kPoseSectionLinearWeights, &weights, &n)) != Status::kOk) return s;
  const std::size_t expected = static_cast<std::size_t>(kPoseClassCount) * p->dims;
  if (n != expected) return reader_.fail("pose linear weights: %zu floats, expected 8*dims = %zu", n, expected);
  const float* bias = nullptr;
  if ((s = reader_.section_array(kPoseSectionLinearBias, &bias, &n)) != Status::kOk) return s;
  if (n != kPoseClassCount) return reader_.fail("pose linear bias: %zu floats, expected 8", n);
  for (std::size_t i = 0; i < expected; ++i)
    if (!std::isfinite(weights[i])) return reader_.fail("pose linear weights: non-finite value at %zu", i);
  for (int k = 0; k < kPoseClassCount; ++k)
    if (!std::isfinite(bias[k])) return reader_.fail("pose linear bias: non-finite value at %d", k);
  params_ = p;
  projection_ = expansion_ = subspace_atoms_ = nullptr;
  class_ranges_ = nullptr;
  linear_weights_ = weights;
  linear_bias_ = bias;
  return Status::kOk;
}

const char* PoseModel::solver_name() const {
  if (params_ == nullptr) return "none";
  return params_->solver == kPoseSolverLinear ? "linear" : "src-pinv";
}

}  // namespace ubd
