#include "engine/detect/detector_model.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>

#include "engine/blob/blob_format.h"
#include "engine/blob/blob_reader.h"
#include "engine/core/upper_body.h"

namespace ubd {
namespace {

using bundle_blob::BundleMember;
using bundle_blob::BundleParams;

// Generous bounds on the mapping: a member box maps to a square between a hundredth and a
// hundred times its height, displaced by at most a hundred box sizes. Outside is a typo.
constexpr float kMaxSidePerH = 100.f, kMinSidePerH = 0.01f, kMaxShift = 100.f;
constexpr float kMaxScoreMagnitude = 1e6f;

bool label_ok(const char (&label)[bundle_blob::kLabelBytes]) {
  std::size_t n = 0;
  while (n < sizeof label && label[n] != '\0') {
    const char c = label[n];
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
    ++n;
  }
  if (n == sizeof label) return false;  // no terminating NUL
  for (std::size_t i = n; i < sizeof label; ++i)
    if (label[i] != '\0') return false;
  return true;
}

}  // namespace

Box MemberMapping::map(const Box& own) const {
  return map_to_upper_body(own, UpperBodyMapping{side_per_h, top_per_h, dx_per_w});
}

Status DetectorModel::fail(const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  std::vsnprintf(error_, sizeof error_, format, args);
  va_end(args);
  clear();
  return Status::kBadModel;
}

void DetectorModel::clear() {
  member_count_ = 0;
  bundle_ = false;
  fusion_ = bundle_blob::Fusion::kUnion;
  agreement_ = AgreementParams();
}

namespace {

NmsParams own_nms(const detector_blob::DetectorParams& p) {
  NmsParams n;
  n.type = static_cast<detector_blob::NmsType>(p.nms_type);
  n.overlap_kind = static_cast<detector_blob::NmsOverlap>(p.nms_overlap_kind);
  n.overlap = p.nms_overlap;
  n.score_threshold = p.nms_score_threshold;
  return n;
}

}  // namespace

Status DetectorModel::open(const void* data, std::size_t size) {
  clear();
  error_[0] = '\0';
  // The header's kind decides which view reads the blob; everything else (including a
  // header too short to hold a kind) is left to the plain detector's reader and its messages.
  blob::BlobHeader h{};
  if (data != nullptr && size >= sizeof h) {
    std::memcpy(&h, data, sizeof h);
    if (std::memcmp(h.magic, blob::kMagic, sizeof h.magic) == 0 && h.model_kind == blob::kKindDetectorBundle)
      return open_bundle(data, size);
  }
  const Status s = members_[0].open(data, size);
  if (s != Status::kOk) {
    std::snprintf(error_, sizeof error_, "%s", members_[0].error());
    return s;
  }
  mappings_[0] = MemberMapping();
  nms_ = own_nms(members_[0].params());
  member_nms_[0] = nms_;
  pyramid_ = members_[0].pyramid_config();
  member_count_ = 1;
  return Status::kOk;
}

Status DetectorModel::open_bundle(const void* data, std::size_t size) {
  BlobReader reader;
  if (reader.open(data, size, blob::kKindDetectorBundle) != Status::kOk) return fail("bundle: %s", reader.error());
  const BundleParams* params = nullptr;
  const BundleMember* entries = nullptr;
  const std::uint8_t* blobs = nullptr;
  std::size_t n_params = 0, n_entries = 0, blob_bytes = 0;
  if (reader.section_array(bundle_blob::kParams, &params, &n_params) != Status::kOk ||
      reader.section_array(bundle_blob::kMembers, &entries, &n_entries) != Status::kOk ||
      reader.section_array(bundle_blob::kMemberBlobs, &blobs, &blob_bytes) != Status::kOk)
    return fail("bundle: %s", reader.error());
  if (n_params != 1) return fail("bundle: params section holds %zu entries, expected 1", n_params);
  const BundleParams& p = *params;
  for (std::int32_t r : p.reserved)
    if (r != 0) return fail("bundle: reserved parameter fields are not zero");
  if (p.member_count < 1 || p.member_count > bundle_blob::kMaxMembers)
    return fail("bundle: %u members, a bundle holds 1 to %u", p.member_count, bundle_blob::kMaxMembers);
  if (n_entries != p.member_count)
    return fail("bundle: member table holds %zu entries but the params say %u members", n_entries, p.member_count);
  if (p.nms_type < 0 || p.nms_type > 1 || p.nms_overlap_kind < 0 || p.nms_overlap_kind > 1 ||
      !(p.nms_overlap >= 0.f && p.nms_overlap <= 1.f) || std::isnan(p.nms_score_threshold))
    return fail("bundle: NMS parameters invalid (type %d, overlap kind %d, overlap %g, threshold %g)", p.nms_type,
                p.nms_overlap_kind, static_cast<double>(p.nms_overlap), static_cast<double>(p.nms_score_threshold));
  if (p.fusion == static_cast<std::int32_t>(bundle_blob::Fusion::kUnion)) {
    if (p.agree_iou != 0.f || p.agree_weight != 0.f || p.agree_box_vote != 0 || p.member_vote_iou != 0.f)
      return fail(
          "bundle: union fusion with agreement parameters set (iou %g, weight %g, box vote %d, member vote %g; all "
          "must be 0)",
          static_cast<double>(p.agree_iou), static_cast<double>(p.agree_weight), p.agree_box_vote,
          static_cast<double>(p.member_vote_iou));
  } else if (p.fusion == static_cast<std::int32_t>(bundle_blob::Fusion::kAgreement)) {
    if (!(p.agree_iou > 0.f && p.agree_iou <= 1.f) || !(p.agree_weight >= 0.f && p.agree_weight <= 100.f))
      return fail("bundle: agreement fusion needs iou in (0, 1] and weight in [0, 100] (got %g, %g)",
                  static_cast<double>(p.agree_iou), static_cast<double>(p.agree_weight));
    if (p.agree_box_vote != 0 && p.agree_box_vote != 1)
      return fail("bundle: agreement box vote is %d (0 or 1)", p.agree_box_vote);
    if (!(p.member_vote_iou >= 0.f && p.member_vote_iou <= 1.f))
      return fail("bundle: member vote IoU %g is outside [0, 1] (0 = off)", static_cast<double>(p.member_vote_iou));
  } else {
    return fail("bundle: unknown fusion %d (0 union, 1 agreement)", p.fusion);
  }

  std::uint64_t previous_end = 0;
  for (std::uint32_t i = 0; i < p.member_count; ++i) {
    const BundleMember& e = entries[i];
    for (std::int32_t r : e.reserved)
      if (r != 0) return fail("bundle: member %u: reserved fields are not zero", i);
    if (!label_ok(e.label)) return fail("bundle: member %u: label is not [a-z0-9_]* NUL-padded within 16 bytes", i);
    if (e.offset % blob::kAlignment != 0)
      return fail("bundle: member %u: offset %llu is not a multiple of %u", i,
                  static_cast<unsigned long long>(e.offset), blob::kAlignment);
    if (e.offset < previous_end)
      return fail("bundle: member %u: offset %llu overlaps the previous member (members are stored in order)", i,
                  static_cast<unsigned long long>(e.offset));
    if (e.offset > blob_bytes || e.size > blob_bytes - e.offset)
      return fail("bundle: member %u: %llu bytes at offset %llu run past the %zu-byte member section (truncated?)", i,
                  static_cast<unsigned long long>(e.size), static_cast<unsigned long long>(e.offset), blob_bytes);
    previous_end = e.offset + e.size;
    const float map_values[3] = {e.side_per_h, e.top_per_h, e.dx_per_w};
    if (!std::isfinite(map_values[0]) || !std::isfinite(map_values[1]) || !std::isfinite(map_values[2]))
      return fail("bundle: member %u: box mapping (%g, %g, %g) is not finite", i, static_cast<double>(e.side_per_h),
                  static_cast<double>(e.top_per_h), static_cast<double>(e.dx_per_w));
    if (!(e.side_per_h >= kMinSidePerH && e.side_per_h <= kMaxSidePerH) || std::fabs(e.top_per_h) > kMaxShift ||
        std::fabs(e.dx_per_w) > kMaxShift)
      return fail("bundle: member %u: box mapping side %gh, top %+gh, centre %+gw out of range", i,
                  static_cast<double>(e.side_per_h), static_cast<double>(e.top_per_h), static_cast<double>(e.dx_per_w));
    if (!std::isfinite(e.score_scale) || !std::isfinite(e.score_offset))
      return fail("bundle: member %u: score calibration (scale %g, offset %g) is not finite", i,
                  static_cast<double>(e.score_scale), static_cast<double>(e.score_offset));
    if (!(e.score_scale > 0.f) || e.score_scale > kMaxScoreMagnitude || std::fabs(e.score_offset) > kMaxScoreMagnitude)
      return fail("bundle: member %u: score calibration (scale %g, offset %g) out of range (scale must be > 0)", i,
                  static_cast<double>(e.score_scale), static_cast<double>(e.score_offset));
    // A complete detector blob in place: its own container, CRC, params and trees.
    if (members_[i].open(blobs + e.offset, static_cast<std::size_t>(e.size)) != Status::kOk)
      return fail("bundle: member %u: %s", i, members_[i].error());
    MemberMapping& m = mappings_[i];
    m.side_per_h = e.side_per_h;
    m.top_per_h = e.top_per_h;
    m.dx_per_w = e.dx_per_w;
    m.score_scale = e.score_scale;
    m.score_offset = e.score_offset;
    m.label = e.label;
    member_nms_[i] = own_nms(members_[i].params());
  }
  member_count_ = static_cast<int>(p.member_count);  // check_agreement() reads the members
  if (const Status s = check_agreement(); s != Status::kOk) return s;
  nms_.type = static_cast<detector_blob::NmsType>(p.nms_type);
  nms_.overlap_kind = static_cast<detector_blob::NmsOverlap>(p.nms_overlap_kind);
  nms_.overlap = p.nms_overlap;
  nms_.score_threshold = p.nms_score_threshold;
  fusion_ = static_cast<bundle_blob::Fusion>(p.fusion);
  agreement_.iou = p.agree_iou;
  agreement_.weight = p.agree_weight;
  agreement_.box_vote = p.agree_box_vote == 1;
  agreement_.member_vote_iou = p.member_vote_iou;
  bundle_ = true;
  return Status::kOk;
}

Status DetectorModel::check_agreement() {
  const detector_blob::DetectorParams& a = members_[0].params();
  for (int i = 1; i < member_count_; ++i) {
    const detector_blob::DetectorParams& b = members_[i].params();
    // One pyramid computes one set of channels at one set of scales: all of this must match.
    struct IntField {
      const char* name;
      std::int32_t x, y;
    };
    const IntField ints[] = {
        {"color_mode", a.color_mode, b.color_mode},
        {"grad_mag", a.grad_mag, b.grad_mag},
        {"orient_bins", a.orient_bins, b.orient_bins},
        {"lbp", a.lbp, b.lbp},
        {"shrink", a.shrink, b.shrink},
        {"pre_smooth_radius", a.pre_smooth_radius, b.pre_smooth_radius},
        {"norm_radius", a.norm_radius, b.norm_radius},
        {"post_smooth_radius", a.post_smooth_radius, b.post_smooth_radius},
        {"per_octave", a.per_octave, b.per_octave},
        {"octave_up", a.octave_up, b.octave_up},
        {"approx", a.approx, b.approx},
    };
    for (const IntField& f : ints)
      if (f.x != f.y)
        return fail("bundle: member %d disagrees with member 0 on %s (%d vs %d): one pyramid cannot serve both", i,
                    f.name, f.y, f.x);
    struct FloatField {
      const char* name;
      float x, y;
    };
    const FloatField floats[] = {
        {"norm_const", a.norm_const, b.norm_const},
        {"lambda_color", a.lambda_color, b.lambda_color},
        {"lambda_magnitude", a.lambda_magnitude, b.lambda_magnitude},
        {"lambda_histogram", a.lambda_histogram, b.lambda_histogram},
        {"lambda_lbp", a.lambda_lbp, b.lambda_lbp},
    };
    for (const FloatField& f : floats)
      if (std::memcmp(&f.x, &f.y, sizeof f.x) != 0)
        return fail("bundle: member %d disagrees with member 0 on %s (%.9g vs %.9g): one pyramid cannot serve both", i,
                    f.name, static_cast<double>(f.y), static_cast<double>(f.x));
  }
  pyramid_ = members_[0].pyramid_config();
  for (int i = 1; i < member_count_; ++i) {
    const PyramidConfig c = members_[i].pyramid_config();
    pyramid_.pad_h = std::max(pyramid_.pad_h, c.pad_h);
    pyramid_.pad_w = std::max(pyramid_.pad_w, c.pad_w);
    pyramid_.min_h = std::min(pyramid_.min_h, c.min_h);
    pyramid_.min_w = std::min(pyramid_.min_w, c.min_w);
  }
  if (Pyramid::check_config(channel_config(), pyramid_) != Status::kOk)
    return fail("bundle: the shared pyramid (pad %dx%d, smallest level %dx%d) is not supported", pyramid_.pad_h,
                pyramid_.pad_w, pyramid_.min_h, pyramid_.min_w);
  return Status::kOk;
}

}  // namespace ubd
