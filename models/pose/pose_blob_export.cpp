#include "models/pose/pose_blob_export.h"

#include <fstream>

#include "engine/pose/pose_model.h"
#include "models/format/blob_writer.h"

namespace ubd::pose {
namespace {

std::vector<float> row_major(const Eigen::MatrixXf& m) {
  std::vector<float> v(static_cast<std::size_t>(m.size()));
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) v[static_cast<std::size_t>(r * m.cols() + c)] = m(r, c);
  return v;
}

}  // namespace

std::vector<std::uint8_t> pose_blob_bytes(const PoseFeatureSpec& spec, const Dictionary& dict,
                                          const PinvFactors& factors, bool mirror_average, PoseDecision decision) {
  PoseModelParams p{};
  const ChannelConfig cfg = pose_channel_config(spec.kind);
  p.feature_kind = static_cast<std::uint32_t>(spec.kind);
  p.multiscale = spec.multiscale ? 1 : 0;
  p.dims = static_cast<std::uint32_t>(pose_feature_dims(spec));
  p.class_count = kPoseClassCount;
  p.atoms = static_cast<std::uint32_t>(dict.size());
  p.rank = static_cast<std::uint32_t>(factors.rank());
  p.solver = kPoseSolverPinv;
  p.crop_size = kPoseCropSize;
  p.shrink = static_cast<std::uint32_t>(cfg.shrink);
  p.lbp_riu2 = 1;
  p.norm_const = cfg.norm_const;
  p.norm_radius = static_cast<std::uint32_t>(cfg.norm_radius);
  p.mirror_average = mirror_average ? 1 : 0;
  p.decision = static_cast<std::uint32_t>(decision);
  p.ridge = static_cast<float>(factors.ridge);
  p.luv_weight = spec.luv_weight;

  std::vector<std::uint32_t> ranges(dict.ranges.begin(), dict.ranges.end());
  BlobWriter w(blob::kKindPoseClassifier);
  w.add_struct(kPoseSectionParams, p);
  w.add_array(kPoseSectionProjection, row_major(factors.projection));
  w.add_array(kPoseSectionExpansion, row_major(factors.expansion));
  w.add_array(kPoseSectionClassRanges, ranges);
  if (pose_decision_needs_atoms(decision)) w.add_array(kPoseSectionSubspaceAtoms, row_major(factors.subspace_atoms));
  return w.finish();
}

bool write_pose_blob(const std::string& path, const PoseFeatureSpec& spec, const Dictionary& dict,
                     const PinvFactors& factors, bool mirror_average, PoseDecision decision, std::string* error) {
  const std::vector<std::uint8_t> bytes = pose_blob_bytes(spec, dict, factors, mirror_average, decision);
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    *error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace ubd::pose
