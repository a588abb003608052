// Offline builder of detector bundle blobs (engine/detect/bundle_format.h): member detector
// blobs copied in place, 64-byte aligned, with each member's box mapping and score
// calibration and the bundle's NMS. The engine's DetectorModel is the judge of validity:
// build_bundle_blob() opens the result and refuses to emit a bundle it rejects (members that
// disagree on channels or scales, bad values), with the engine's message.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/detect/bundle_format.h"
#include "engine/detect/detector_format.h"

namespace ubd {

struct BundleMemberSpec {
  std::vector<std::uint8_t> blob;                     // a complete detector blob (model kind 1)
  float side_per_h = 1, top_per_h = 0, dx_per_w = 0;  // box -> upper-body square
  float score_scale = 1, score_offset = 0;
  std::string label;  // [a-z0-9_]{0,15}: JSON name of the member's own box, e.g. "full_body"
};

struct BundleSpec {
  std::vector<BundleMemberSpec> members;  // 1..4
  detector_blob::NmsType nms_type = detector_blob::NmsType::kGreedyMax;
  detector_blob::NmsOverlap nms_overlap_kind = detector_blob::NmsOverlap::kMin;
  float nms_overlap = 0.65f;
  float nms_score_threshold = -1e30f;  // on calibrated scores (copy_nms() takes the member's, often -inf)
  bundle_blob::Fusion fusion = bundle_blob::Fusion::kUnion;  // bundle_format.h
  float agree_iou = 0, agree_weight = 0;                     // kAgreement only
  bool agree_box_vote = false;                               // kAgreement only
  float member_vote_iou = 0;                                 // kAgreement only; 0 = off
};

// NMS settings of a detector blob (the bundle's defaults: those of its first member).
void copy_nms(const detector_blob::DetectorParams& from, BundleSpec* to);

// The bundle bytes, or an empty vector and `error` when the engine would reject them.
std::vector<std::uint8_t> build_bundle_blob(const BundleSpec& spec, std::string* error);

}  // namespace ubd
