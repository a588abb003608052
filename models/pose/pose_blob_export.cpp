#include "models/pose/pose_blob_export.h"

#include <cstdio>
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

PoseModelParams base_params(const PoseFeatureSpec& spec, bool mirror_average) {
  PoseModelParams p{};
  const ChannelConfig cfg = pose_channel_config(spec.kind);
  p.feature_kind = static_cast<std::uint32_t>(spec.kind);
  p.multiscale = spec.multiscale ? 1 : 0;
  p.dims = static_cast<std::uint32_t>(pose_feature_dims(spec));
  p.class_count = kPoseClassCount;
  p.crop_size = kPoseCropSize;
  p.shrink = static_cast<std::uint32_t>(cfg.shrink);
  p.lbp_riu2 = 1;
  p.norm_const = cfg.norm_const;
  p.norm_radius = static_cast<std::uint32_t>(cfg.norm_radius);
  p.mirror_average = mirror_average ? 1 : 0;
  p.luv_weight = spec.luv_weight;
  return p;
}

}  // namespace

std::vector<std::uint8_t> pose_blob_bytes(const PoseFeatureSpec& spec, const Dictionary& dict,
                                          const PinvFactors& factors, bool mirror_average, PoseDecision decision) {
  PoseModelParams p = base_params(spec, mirror_average);
  p.atoms = static_cast<std::uint32_t>(dict.size());
  p.rank = static_cast<std::uint32_t>(factors.rank());
  p.solver = kPoseSolverPinv;
  p.decision = static_cast<std::uint32_t>(decision);
  p.ridge = static_cast<float>(factors.ridge);

  std::vector<std::uint32_t> ranges(dict.ranges.begin(), dict.ranges.end());
  BlobWriter w(blob::kKindPoseClassifier);
  w.add_struct(kPoseSectionParams, p);
  w.add_array(kPoseSectionProjection, row_major(factors.projection));
  w.add_array(kPoseSectionExpansion, row_major(factors.expansion));
  w.add_array(kPoseSectionClassRanges, ranges);
  if (pose_decision_needs_atoms(decision)) w.add_array(kPoseSectionSubspaceAtoms, row_major(factors.subspace_atoms));
  return w.finish();
}

std::vector<std::uint8_t> pose_linear_blob_bytes(const PoseFeatureSpec& spec, const LinearModel& model,
                                                 bool mirror_average) {
  PoseModelParams p = base_params(spec, mirror_average);
  p.atoms = 0;
  p.rank = 0;
  p.solver = kPoseSolverLinear;
  p.decision = static_cast<std::uint32_t>(PoseDecision::kShare);
  p.ridge = static_cast<float>(model.lambda);
  BlobWriter w(blob::kKindPoseClassifier);
  w.add_struct(kPoseSectionParams, p);
  w.add_array(kPoseSectionLinearWeights, row_major(model.weights));
  w.add_array(kPoseSectionLinearBias, std::vector<float>(model.bias.data(), model.bias.data() + model.bias.size()));
  return w.finish();
}

bool write_file_atomically(const std::string& path, const std::vector<std::uint8_t>& bytes, std::string* error) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      std::remove(tmp.c_str());
      *error = "cannot write " + tmp;
      return false;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    *error = "cannot rename " + tmp + " to " + path;
    return false;
  }
  return true;
}

bool write_pose_blob(const std::string& path, const PoseFeatureSpec& spec, const Dictionary& dict,
                     const PinvFactors& factors, bool mirror_average, PoseDecision decision, std::string* error) {
  return write_file_atomically(path, pose_blob_bytes(spec, dict, factors, mirror_average, decision), error);
}

}  // namespace ubd::pose
