#include "models/format/detector_blob.h"

#include <cstring>
#include <limits>

#include "engine/blob/blob_format.h"
#include "engine/channels/channel_config.h"
#include "engine/cli/output_file.h"
#include "engine/detect/detector_model.h"
#include "models/format/blob_writer.h"

namespace ubd {

detector_blob::DetectorParams default_detector_params() {
  detector_blob::DetectorParams p{};
  p.model_h = 100;
  p.model_w = 41;
  p.padded_h = 128;
  p.padded_w = 64;
  p.stride = 4;
  p.tree_depth = 2;
  p.nodes_per_tree = 7;
  p.color_mode = static_cast<std::int32_t>(ColorMode::kLuv);
  p.grad_mag = 1;
  p.orient_bins = 6;
  p.lbp = 0;
  p.shrink = 4;
  p.pre_smooth_radius = 1;
  p.norm_radius = 5;
  p.norm_const = 0.005f;
  p.post_smooth_radius = 1;
  p.per_octave = 8;
  p.octave_up = 0;
  p.approx = 7;
  p.lambda_color = 0.f;
  p.lambda_magnitude = 0.11579f;
  p.lambda_histogram = 0.11579f;
  p.lambda_lbp = 0.11579f;
  p.pad_h = 16;
  p.pad_w = 12;
  p.min_h = 100;
  p.min_w = 41;
  p.nms_type = static_cast<std::int32_t>(detector_blob::NmsType::kGreedyMax);
  p.nms_overlap_kind = static_cast<std::int32_t>(detector_blob::NmsOverlap::kMin);
  p.nms_overlap = 0.65f;
  p.nms_score_threshold = -std::numeric_limits<float>::infinity();
  return p;
}

std::vector<std::uint8_t> build_detector_blob(const DetectorModelData& m, std::string* error) {
  BlobWriter w(blob::kKindDetector);
  w.add_struct(detector_blob::kParams, m.params);
  w.add_array(detector_blob::kFeatures, m.features);
  w.add_array(detector_blob::kThresholds, m.thresholds);
  w.add_array(detector_blob::kChildren, m.children);
  w.add_array(detector_blob::kValues, m.values);
  w.add_array(detector_blob::kStageThresholds, m.stage_thresholds);
  return engine_accepted_blob(w.finish(), error);
}

std::vector<std::uint8_t> engine_accepted_blob(std::vector<std::uint8_t> bytes, std::string* error) {
  std::vector<std::uint64_t> aligned(bytes.size() / 8 + 1);
  std::memcpy(aligned.data(), bytes.data(), bytes.size());
  DetectorModel check;
  if (check.open(aligned.data(), bytes.size()) != Status::kOk) {
    if (error) *error = check.error();
    return {};
  }
  return bytes;
}

bool write_detector_blob(const DetectorModelData& model, const std::string& path, const std::string& invalid_prefix,
                         std::size_t* bytes, std::string* error) {
  std::string why;
  const std::vector<std::uint8_t> blob = build_detector_blob(model, &why);
  if (blob.empty()) {
    *error = invalid_prefix + why;
    return false;
  }
  *bytes = blob.size();
  return cli::write_file_atomically(path, std::string(blob.begin(), blob.end()), error);
}

}  // namespace ubd
