// Sections of a detector bundle blob (model kind blob::kKindDetectorBundle): several complete
// detector blobs stored in place, scanned over one shared pyramid, their boxes mapped to the
// upper-body square (DESIGN.md section 6) and their scores calibrated onto one scale so that a
// single NMS can fuse them. Spec: models/format/BLOB_FORMAT.md ("Detector bundles").
#pragma once

#include <cstdint>

namespace ubd::bundle_blob {

constexpr std::uint32_t kMaxMembers = 4;
constexpr std::uint32_t kLabelBytes = 16;

enum SectionId : std::uint32_t {
  kParams = 1,       // one BundleParams
  kMembers = 2,      // BundleMember[member_count]
  kMemberBlobs = 3,  // u8[]: the member detector blobs, each at a 64-byte aligned offset
};

enum class Fusion : std::int32_t { kUnion = 0, kAgreement = 1 };

struct BundleParams {
  std::uint32_t member_count;  // 1 .. kMaxMembers
  // NMS over the mapped, calibrated boxes of all members (same meaning as DetectorParams').
  std::int32_t nms_type;          // detector_blob::NmsType
  std::int32_t nms_overlap_kind;  // detector_blob::NmsOverlap
  float nms_overlap;
  float nms_score_threshold;  // on calibrated scores
  // How the members' boxes are fused (Fusion): kUnion = the NMS above over every member's raw
  // windows; kAgreement = each member's own NMS first, then a box of a later member that
  // overlaps an earlier member's box by IoU >= agree_iou adds agree_weight x its score to the
  // best such box and is dropped (one box per person and member), then the NMS above.
  std::int32_t fusion;
  float agree_iou;     // kAgreement: (0, 1]; kUnion: 0
  float agree_weight;  // kAgreement: [0, 100]; kUnion: 0
  // kAgreement: 1 = box voting, the second opinion also moves the earlier box toward its own,
  // weighted by the scores (bundle_fusion.h); 0 = the earlier box keeps its place. kUnion: 0.
  std::int32_t agree_box_vote;
  // kAgreement: box voting inside each member's own NMS, IoU in (0, 1] (bundle_fusion.h,
  // AgreementParams::member_vote_iou); 0 = off. kUnion: 0.
  float member_vote_iou;
  std::int32_t reserved[6];  // zero
};
static_assert(sizeof(BundleParams) == 64, "BundleParams layout");

struct BundleMember {
  std::uint64_t offset;  // of the member blob from the start of section kMemberBlobs; multiple of 64
  std::uint64_t size;    // bytes of the member blob (its header's total_size)
  // Member box (x, y, w, h) -> upper-body square: side = side_per_h * h, top = y + top_per_h * h,
  // centre x = x + w/2 + dx_per_w * w. (1, 0, 0) for a member whose windows are the square.
  float side_per_h, top_per_h, dx_per_w;
  // Calibrated score = score * score_scale + score_offset (scale > 0: the order within a
  // member is kept, so its own NMS decisions do not change).
  float score_scale, score_offset;
  std::int32_t reserved[3];  // zero
  char label[kLabelBytes];   // [a-z0-9_]*, NUL-padded: names the member's own box in JSON ("full_body")
};
static_assert(sizeof(BundleMember) == 64, "BundleMember layout");

}  // namespace ubd::bundle_blob
