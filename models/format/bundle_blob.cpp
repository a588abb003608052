#include "models/format/bundle_blob.h"

#include <cstring>

#include "engine/blob/blob_format.h"
#include "engine/detect/bundle_format.h"
#include "engine/detect/detector_model.h"
#include "models/format/blob_writer.h"
#include "models/format/detector_blob.h"

namespace ubd {

void copy_nms(const detector_blob::DetectorParams& from, BundleSpec* to) {
  to->nms_type = static_cast<detector_blob::NmsType>(from.nms_type);
  to->nms_overlap_kind = static_cast<detector_blob::NmsOverlap>(from.nms_overlap_kind);
  to->nms_overlap = from.nms_overlap;
  to->nms_score_threshold = from.nms_score_threshold;
}

std::vector<std::uint8_t> build_bundle_blob(const BundleSpec& spec, std::string* error) {
  bundle_blob::BundleParams params{};
  params.member_count = static_cast<std::uint32_t>(spec.members.size());
  params.nms_type = static_cast<std::int32_t>(spec.nms_type);
  params.nms_overlap_kind = static_cast<std::int32_t>(spec.nms_overlap_kind);
  params.nms_overlap = spec.nms_overlap;
  params.nms_score_threshold = spec.nms_score_threshold;
  params.fusion = static_cast<std::int32_t>(spec.fusion);
  params.agree_iou = spec.agree_iou;
  params.agree_weight = spec.agree_weight;
  params.agree_box_vote = spec.agree_box_vote ? 1 : 0;
  params.member_vote_iou = spec.member_vote_iou;

  std::vector<bundle_blob::BundleMember> table(spec.members.size());
  std::vector<std::uint8_t> blobs;
  for (std::size_t i = 0; i < spec.members.size(); ++i) {
    const BundleMemberSpec& m = spec.members[i];
    if (m.label.size() >= bundle_blob::kLabelBytes) {
      if (error) *error = "member " + std::to_string(i) + ": label '" + m.label + "' is longer than 15 characters";
      return {};
    }
    // Members start on 64-byte marks of the section (itself 64-byte aligned), so each is
    // aligned in memory exactly as a blob of its own would be.
    blobs.resize((blobs.size() + blob::kAlignment - 1) / blob::kAlignment * blob::kAlignment, 0);
    bundle_blob::BundleMember& e = table[i];
    e.offset = blobs.size();
    e.size = m.blob.size();
    e.side_per_h = m.side_per_h;
    e.top_per_h = m.top_per_h;
    e.dx_per_w = m.dx_per_w;
    e.score_scale = m.score_scale;
    e.score_offset = m.score_offset;
    std::memcpy(e.label, m.label.data(), m.label.size());
    blobs.insert(blobs.end(), m.blob.begin(), m.blob.end());
  }

  BlobWriter w(blob::kKindDetectorBundle);
  w.add_struct(bundle_blob::kParams, params);
  w.add_array(bundle_blob::kMembers, table);
  w.add_array(bundle_blob::kMemberBlobs, blobs);
  return engine_accepted_blob(w.finish(), error);
}

}  // namespace ubd
