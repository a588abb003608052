// Read-only view of what a Detector runs: a plain detector blob (one cascade) or a detector
// bundle (1..4 cascades over one shared pyramid, models/format/BLOB_FORMAT.md). The blob's
// bytes are used in place, nothing is copied.
//
// open() accepts either kind. A plain blob behaves exactly as before bundles existed: one
// member, boxes and scores as the cascade gives them. A bundle is checked as a whole: its
// tables (counts, offsets, sizes, alignment, mapping and calibration values), every member as
// a complete detector blob (its own CRC, params and trees, CascadeModel), and that all members
// agree on what the shared pyramid computes (channels, scales per octave, octaves up,
// approximation, lambdas). Members may differ in window, stride, trees and padding: the
// pyramid is padded by the largest member padding and each member scans its own padded
// sub-rectangle of every level.
#pragma once

#include <cstddef>
#include <cstdint>

#include "engine/channels/channel_config.h"
#include "engine/channels/pyramid.h"
#include "engine/core/box.h"
#include "engine/core/status.h"
#include "engine/detect/bundle_format.h"
#include "engine/detect/cascade_model.h"
#include "engine/detect/detector_format.h"
#include "engine/detect/bundle_fusion.h"
#include "engine/detect/nms.h"

namespace ubd {

// How a member's boxes and scores are brought onto the bundle's common footing.
struct MemberMapping {
  float side_per_h = 1, top_per_h = 0, dx_per_w = 0;  // box -> upper-body square (bundle_format.h)
  float score_scale = 1, score_offset = 0;
  const char* label = "";  // name of the member's own box in outputs ("" when unnamed)
  bool identity_box() const { return side_per_h == 1 && top_per_h == 0 && dx_per_w == 0; }
  // The upper-body square of a member box (double arithmetic, one rounding to float per field).
  Box map(const Box& own) const;
  float calibrate(float score) const { return score * score_scale + score_offset; }
};

class DetectorModel {
 public:
  static constexpr int kMaxMembers = static_cast<int>(bundle_blob::kMaxMembers);
  static constexpr std::size_t kErrorCapacity = 256;

  // `data` must stay valid (and unchanged) while the model is used.
  Status open(const void* data, std::size_t size);
  const char* error() const { return error_; }
  bool valid() const { return member_count_ > 0; }

  bool is_bundle() const { return bundle_; }
  int member_count() const { return member_count_; }
  const CascadeModel& member(int i) const { return members_[i]; }
  const MemberMapping& mapping(int i) const { return mappings_[i]; }
  // NMS over all members' (mapped, calibrated) boxes: the bundle's, or the plain blob's own.
  const NmsParams& nms_params() const { return nms_; }
  // Member i's own NMS (from its blob): what agreement fusion applies to its boxes first; the
  // members' entries are contiguous, so &member_nms_params(0) is the array fusion takes.
  const NmsParams& member_nms_params(int i) const { return member_nms_[i]; }
  // How members' boxes are fused (a plain blob: kUnion, i.e. just its NMS).
  bundle_blob::Fusion fusion() const { return fusion_; }
  const AgreementParams& agreement() const { return agreement_; }
  // The run-time arithmetic of the channel kernels (not in the blob: reference unless
  // set_arithmetic() says otherwise; a Detector takes it at init).
  void set_arithmetic(Arithmetic arithmetic) { arithmetic_ = arithmetic; }
  Arithmetic arithmetic() const { return arithmetic_; }

  // The shared pyramid: every member's channels; the members' common scale settings, the
  // largest padding and the smallest minimum level size (a plain blob: its own settings).
  ChannelConfig channel_config() const {
    ChannelConfig c = members_[0].channel_config();
    c.arithmetic = arithmetic_;
    return c;
  }
  PyramidConfig pyramid_config() const { return pyramid_; }

  // Member 0 (the only member of a plain blob): the single-cascade view earlier code uses.
  const detector_blob::DetectorParams& params() const { return members_[0].params(); }
  int tree_count() const { return members_[0].tree_count(); }
  int nodes_per_tree() const { return members_[0].nodes_per_tree(); }
  int window_cells_h() const { return members_[0].window_cells_h(); }
  int window_cells_w() const { return members_[0].window_cells_w(); }
  const detector_blob::FeatureRef* features() const { return members_[0].features(); }
  const float* thresholds() const { return members_[0].thresholds(); }
  const std::uint32_t* children() const { return members_[0].children(); }
  const float* values() const { return members_[0].values(); }
  const float* stage_thresholds() const { return members_[0].stage_thresholds(); }

 private:
  Status open_bundle(const void* data, std::size_t size);
  Status check_agreement();
  Status fail(const char* format, ...) __attribute__((format(printf, 2, 3)));
  void clear();

  CascadeModel members_[kMaxMembers];
  MemberMapping mappings_[kMaxMembers];
  int member_count_ = 0;
  bool bundle_ = false;
  NmsParams nms_;
  NmsParams member_nms_[kMaxMembers];
  bundle_blob::Fusion fusion_ = bundle_blob::Fusion::kUnion;
  AgreementParams agreement_;
  PyramidConfig pyramid_;
  Arithmetic arithmetic_ = Arithmetic::kReference;
  char error_[kErrorCapacity] = {};
};

}  // namespace ubd
