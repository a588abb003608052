// Detector bundles (several cascades over one pyramid), against bundles assembled byte by byte
// here, independently of the offline writer, so a shared misreading of the format cannot hide:
// - a one-member bundle with the identity mapping gives exactly its member's detections;
// - a two-member bundle (ubd_upperbody_b, 12x12 pad; AcfInria, 16x12 pad, mapped and
//   calibrated) gives exactly the NMS of the union of each member's own raw windows, mapped
//   and calibrated by this test, also with AcfInria on the general-depth kernel;
// - detect() allocates nothing with a bundle, on every ISA;
// - every kind of bad bundle is refused with a message naming what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "engine/blob/blob_format.h"
#include "engine/blob/blob_reader.h"
#include "engine/blob/crc32.h"
#include "engine/detect/bundle_format.h"
#include "engine/detect/bundle_fusion.h"
#include "engine/detect/detector.h"
#include "engine/detect/detector_model.h"
#include "engine/detect/nms.h"
#include "simd/isa.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/aligned_blob.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

using bundle_blob::BundleMember;
using bundle_blob::BundleParams;

// AcfInria's box -> upper-body square (models/shipped/ubd_upperbody_b.md, fitted) and a score
// calibration of the kind `ubd-offline bundle --calibrate-neg` chooses.
constexpr float kAcfSide = 0.415f, kAcfTop = 0.003f, kAcfDx = 0.002f;
constexpr float kAcfScale = 0.120744f, kAcfOffset = 0.85598f;

struct Member {
  std::vector<std::uint8_t> blob;
  float side = 1, top = 0, dx = 0, scale = 1, offset = 0;
  const char* label = "";
};

std::size_t up64(std::size_t n) { return (n + 63) / 64 * 64; }

void put_entry(std::vector<std::uint8_t>& b, int index, std::uint32_t id, std::uint32_t element_size,
               std::uint64_t offset, std::uint64_t count) {
  const blob::BlobSectionEntry e{id, element_size, offset, count, 0};
  std::memcpy(b.data() + 64 + 32 * index, &e, sizeof e);
}

// Header, table of three sections (params, members, member blobs), members 64-byte aligned
// inside the last section; `count_override` writes another member count into the params.
std::vector<std::uint8_t> assemble(const std::vector<Member>& members, int count_override = -1) {
  BundleParams p{};
  p.member_count = count_override >= 0 ? static_cast<std::uint32_t>(count_override)
                                       : static_cast<std::uint32_t>(members.size());
  p.nms_type = 1;
  p.nms_overlap_kind = 1;
  p.nms_overlap = 0.65f;
  p.nms_score_threshold = -std::numeric_limits<float>::infinity();
  std::vector<BundleMember> table(members.size());
  std::vector<std::uint8_t> blobs;
  for (std::size_t i = 0; i < members.size(); ++i) {
    blobs.resize(up64(blobs.size()), 0);
    BundleMember& e = table[i];
    std::memset(&e, 0, sizeof e);
    e.offset = blobs.size();
    e.size = members[i].blob.size();
    e.side_per_h = members[i].side;
    e.top_per_h = members[i].top;
    e.dx_per_w = members[i].dx;
    e.score_scale = members[i].scale;
    e.score_offset = members[i].offset;
    std::strncpy(e.label, members[i].label, sizeof e.label - 1);
    blobs.insert(blobs.end(), members[i].blob.begin(), members[i].blob.end());
  }
  const std::size_t params_at = up64(64 + 3 * 32);
  const std::size_t table_at = up64(params_at + sizeof p);
  const std::size_t blobs_at = up64(table_at + table.size() * sizeof(BundleMember));
  const std::size_t total = up64(blobs_at + blobs.size());
  std::vector<std::uint8_t> b(total, 0);
  blob::BlobHeader h{};
  std::memcpy(h.magic, blob::kMagic, 8);
  h.format_version = blob::kFormatVersion;
  h.model_kind = blob::kKindDetectorBundle;
  h.total_size = total;
  h.section_count = 3;
  h.section_table_offset = 64;
  std::memcpy(b.data(), &h, sizeof h);
  put_entry(b, 0, bundle_blob::kParams, sizeof p, params_at, 1);
  put_entry(b, 1, bundle_blob::kMembers, sizeof(BundleMember), table_at, table.size());
  put_entry(b, 2, bundle_blob::kMemberBlobs, 1, blobs_at, blobs.size());
  std::memcpy(b.data() + params_at, &p, sizeof p);
  if (!table.empty()) std::memcpy(b.data() + table_at, table.data(), table.size() * sizeof(BundleMember));
  if (!blobs.empty()) std::memcpy(b.data() + blobs_at, blobs.data(), blobs.size());
  const std::uint32_t crc = crc32(b.data() + blob::kCrcStart, total - blob::kCrcStart);
  std::memcpy(b.data() + 24, &crc, 4);
  return b;
}

std::vector<std::uint8_t> shipped(const char* name) {
  return test::read_bytes(test::data_path(std::string("../models/shipped/") + name));
}

// A detector blob with its params edited (CRC recomputed).
std::vector<std::uint8_t> edit_params(const std::vector<std::uint8_t>& bytes,
                                      void (*edit)(detector_blob::DetectorParams*)) {
  test::AlignedBlob a(bytes);
  edit(a.section<detector_blob::DetectorParams>(detector_blob::kParams));
  a.reseal();
  return std::vector<std::uint8_t>(a.data(), a.data() + a.size());
}

std::string open_error(const std::vector<std::uint8_t>& bytes) {
  test::AlignedBlob a(bytes);
  DetectorModel m;
  const Status s = m.open(a.data(), a.size());
  if (s == Status::kOk) return "";
  EXPECT_EQ(s, Status::kBadModel);
  EXPECT_FALSE(m.valid());
  return m.error();
}

// Runs a model over a frame; detections copied out.
std::vector<Detection> run(DetectorModel& model, const ImageView& frame, bool nms) {
  std::vector<std::uint8_t> arena(Detector::arena_bytes(model, frame.width, frame.height));
  Detector d;
  EXPECT_EQ(d.init(model, frame.width, frame.height, arena.data(), arena.size()), Status::kOk);
  DetectOptions o;
  o.nms = nms;
  Detections found;
  EXPECT_EQ(d.detect(frame, &found, o), Status::kOk);
  return std::vector<Detection>(found.items, found.items + found.count);
}

bool same_box(const Box& a, const Box& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_identical(const std::vector<Detection>& got, const std::vector<Detection>& want, const char* what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_TRUE(same_box(got[i].box, want[i].box)) << what << " " << i << ": " << got[i].box.x << "," << got[i].box.y
                                                   << " vs " << want[i].box.x << "," << want[i].box.y;
    EXPECT_EQ(got[i].score, want[i].score) << what << " " << i;
    EXPECT_EQ(got[i].member, want[i].member) << what << " " << i;
    EXPECT_TRUE(same_box(got[i].source, want[i].source)) << what << " " << i;
  }
}

class DetectorBundle : public ::testing::Test {
 protected:
  void SetUp() override {
    ub_ = shipped("ubd_upperbody_b.ubm");
    acf_ = shipped("acfinria.ubm");
    ASSERT_FALSE(ub_.empty());
    ASSERT_FALSE(acf_.empty());
    ASSERT_TRUE(test::read_ppm(test::data_path("golden/test640x480.ppm"), &frame_));
    ASSERT_TRUE(test::read_ppm(test::data_path("golden/crop001501.ppm"), &crop_));
  }
  void TearDown() override { force_isa(best_isa()); }
  // The agreement test's body, with and without box voting.
  void check_agreement_fusion(int box_vote, float member_vote_iou);
  Member acf_member() const {
    Member m{acf_, kAcfSide, kAcfTop, kAcfDx, kAcfScale, kAcfOffset, "full_body"};
    return m;
  }
  std::vector<std::uint8_t> ub_, acf_;
  test::RgbImage frame_, crop_;
};

TEST_F(DetectorBundle, OpensAndDescribesTheSharedPyramid) {
  test::AlignedBlob a(assemble({Member{ub_}, acf_member()}));
  DetectorModel m;
  ASSERT_EQ(m.open(a.data(), a.size()), Status::kOk) << m.error();
  EXPECT_TRUE(m.is_bundle());
  EXPECT_EQ(m.member_count(), 2);
  // The largest pad (AcfInria's 16 rows) and the smallest level (the upper body's 40x40).
  const PyramidConfig pc = m.pyramid_config();
  EXPECT_EQ(pc.pad_h, 16);
  EXPECT_EQ(pc.pad_w, 12);
  EXPECT_EQ(pc.min_h, 40);
  EXPECT_EQ(pc.min_w, 40);
  EXPECT_EQ(m.member(0).params().pad_h, 12);
  EXPECT_EQ(m.member(1).params().model_h, 100);
  EXPECT_STREQ(m.mapping(1).label, "full_body");
  EXPECT_FLOAT_EQ(m.mapping(1).score_scale, kAcfScale);
  EXPECT_TRUE(m.mapping(0).identity_box());
  EXPECT_FALSE(m.mapping(1).identity_box());
  // Members are used in place inside the bundle's bytes.
  const auto* t = reinterpret_cast<const std::uint8_t*>(m.member(1).thresholds());
  EXPECT_GT(t, a.data());
  EXPECT_LT(t, a.data() + a.size());
  // A plain blob is a one-member model, not a bundle.
  test::AlignedBlob plain(ub_);
  DetectorModel p;
  ASSERT_EQ(p.open(plain.data(), plain.size()), Status::kOk);
  EXPECT_FALSE(p.is_bundle());
  EXPECT_EQ(p.member_count(), 1);
}

TEST_F(DetectorBundle, OneMemberWithTheIdentityMappingGivesExactlyItsMembersDetections) {
  test::AlignedBlob plain_bytes(ub_), bundle_bytes(assemble({Member{ub_}}));
  DetectorModel plain, bundle;
  ASSERT_EQ(plain.open(plain_bytes.data(), plain_bytes.size()), Status::kOk);
  ASSERT_EQ(bundle.open(bundle_bytes.data(), bundle_bytes.size()), Status::kOk) << bundle.error();
  for (test::RgbImage* image : {&frame_, &crop_}) {
    for (bool nms : {true, false}) {
      const std::vector<Detection> want = run(plain, image->view(), nms);
      const std::vector<Detection> got = run(bundle, image->view(), nms);
      ASSERT_FALSE(want.empty());
      expect_identical(got, want, nms ? "nms" : "raw");
    }
  }
}

// The test's own reading of the mapping (DESIGN.md section 6), in double as the spec says.
Box map_box(const Box& b, double side_per_h, double top_per_h, double dx_per_w) {
  const double side = side_per_h * b.h;
  const double cx = b.x + 0.5 * b.w + dx_per_w * b.w;
  return Box{static_cast<float>(cx - 0.5 * side), static_cast<float>(b.y + top_per_h * b.h), static_cast<float>(side),
             static_cast<float>(side)};
}

// `general`: AcfInria with the depth-2 flag cleared, so that its member runs the general-depth
// kernel next to the upper body's depth-2 one.
void expect_union(const std::vector<std::uint8_t>& ub_, const std::vector<std::uint8_t>& acf_,
                  std::vector<test::RgbImage*> images, bool general) {
  const std::vector<std::uint8_t> acf_blob =
      general ? edit_params(acf_, [](detector_blob::DetectorParams* p) { p->tree_depth = 0; }) : acf_;
  Member acf{acf_blob, kAcfSide, kAcfTop, kAcfDx, kAcfScale, kAcfOffset, "full_body"};
  test::AlignedBlob bundle_bytes(assemble({Member{ub_}, acf}));
  DetectorModel bundle;
  ASSERT_EQ(bundle.open(bundle_bytes.data(), bundle_bytes.size()), Status::kOk) << bundle.error();
  // Each member alone over the bundle's scales: the shared pyramid runs down to the smaller
  // member's 40x40 levels, and which exact scale a level is approximated from depends on how
  // many levels there are, so AcfInria's reference pyramid is given the same smallest level.
  // Its padding stays its own (16x12 vs the upper body's 12x12): the bundle pads once by the
  // largest and each member scans from its own offset, which must change nothing.
  test::AlignedBlob ub_alone(ub_);
  test::AlignedBlob acf_alone(
      edit_params(acf_blob, [](detector_blob::DetectorParams* p) { p->min_h = p->min_w = 40; }));
  DetectorModel ub_model, acf_model;
  ASSERT_EQ(ub_model.open(ub_alone.data(), ub_alone.size()), Status::kOk);
  ASSERT_EQ(acf_model.open(acf_alone.data(), acf_alone.size()), Status::kOk) << acf_model.error();

  for (test::RgbImage* image : images) {
    const std::vector<Detection> raw[2] = {run(ub_model, image->view(), false), run(acf_model, image->view(), false)};
    ASSERT_FALSE(raw[0].empty());
    ASSERT_FALSE(raw[1].empty());
    std::vector<Candidate> union_of;
    for (int m = 0; m < 2; ++m) {
      for (std::size_t i = 0; i < raw[m].size(); ++i) {
        Detection d = raw[m][i];
        d.member = m;
        d.source = raw[m][i].box;
        if (m == 1) {
          d.box = map_box(raw[m][i].box, kAcfSide, kAcfTop, kAcfDx);
          d.score = raw[m][i].score * kAcfScale + kAcfOffset;
        }
        // Ties broken member first, then as the member's own (toolbox) order, which its raw
        // output (sorted by score, ties by that order) preserves.
        union_of.push_back(Candidate{d, (static_cast<std::uint64_t>(m) << 32) | i});
      }
    }
    std::vector<Candidate> all = union_of;
    std::vector<std::uint8_t> scratch(all.size());
    NmsParams none;
    none.type = detector_blob::NmsType::kNone;
    none.score_threshold = -std::numeric_limits<float>::infinity();
    const int n_all = non_max_suppression(all.data(), static_cast<int>(all.size()), none, scratch.data());
    NmsParams greedy;  // AcfInria's and the bundle's: greedy, intersection over the smaller box, 0.65
    greedy.score_threshold = -std::numeric_limits<float>::infinity();
    const int kept = non_max_suppression(union_of.data(), static_cast<int>(union_of.size()), greedy, scratch.data());
    std::vector<Detection> want_raw, want;
    for (int i = 0; i < n_all; ++i) want_raw.push_back(all[i].detection);
    for (int i = 0; i < kept; ++i) want.push_back(union_of[i].detection);

    expect_identical(run(bundle, image->view(), false), want_raw, "raw union");
    const std::vector<Detection> got = run(bundle, image->view(), true);
    expect_identical(got, want, "after NMS");
    // Both members contribute on these frames, or the test proves little.
    int from_acf = 0;
    for (const Detection& d : got) from_acf += d.member == 1;
    EXPECT_GT(from_acf, 0);
    EXPECT_LT(from_acf, static_cast<int>(got.size()));
  }
}

TEST_F(DetectorBundle, TwoMembersGiveTheNmsOfTheUnionOfTheirMappedWindows) {
  expect_union(ub_, acf_, {&frame_, &crop_}, false);
}

TEST_F(DetectorBundle, AGeneralDepthMemberBesideADepth2One) { expect_union(ub_, acf_, {&frame_}, true); }

TEST_F(DetectorBundle, DetectAndRescanNeverAllocate) {
  test::AlignedBlob a(assemble({Member{ub_}, acf_member()}));
  DetectorModel m;
  ASSERT_EQ(m.open(a.data(), a.size()), Status::kOk) << m.error();
  const std::size_t bytes = Detector::arena_bytes(m, 640, 480);
  ASSERT_GT(bytes, 0u);
  std::vector<std::uint8_t> buffer(bytes + 64);
  Detector d;
  // At an odd buffer address, and one byte short refused.
  EXPECT_EQ(d.init(m, 640, 480, buffer.data(), bytes - 1), Status::kArenaTooSmall);
  ASSERT_EQ(d.init(m, 640, 480, buffer.data() + 7, bytes), Status::kOk);
  int first = -1;
  for (Isa isa : kAllIsas) {
    if (!force_isa(isa)) continue;
    ImageView crop = frame_.view();
    crop.width = 401;
    crop.height = 333;
    ImageView tiny = frame_.view();
    tiny.width = 30;  // below every member: no level, an error code, still no allocation
    tiny.height = 30;
    std::vector<Detection> out(256);
    int count = 0;
    Detections found;
    DetectOptions raw;
    raw.nms = false;
    test::AllocationScope scope;
    EXPECT_EQ(d.detect(crop, &found), Status::kOk);
    EXPECT_EQ(d.detect(frame_.view(), &found, raw), Status::kOk);
    EXPECT_EQ(d.rescan(&found), Status::kOk);
    EXPECT_EQ(d.detect(frame_.view(), out.data(), static_cast<int>(out.size()), &count), Status::kOk);
    d.detect(tiny, &found);
    EXPECT_EQ(scope.allocations(), 0u) << isa_name(isa);
    if (first < 0) first = count;
    EXPECT_EQ(count, first) << isa_name(isa);
  }
}

// Agreement fusion in the detector: the raw windows of the same bundle (nms = false), fused by
// fuse_by_agreement (its semantics: bundle_fusion_test) and then the bundle's NMS; and no
// allocation on the way.
TEST_F(DetectorBundle, AgreementFusionIsTheFusedWindowsThenTheBundleNms) {
  for (int box_vote : {0, 1})
    for (float member_vote_iou : {0.f, 0.5f}) {
      SCOPED_TRACE(box_vote ? "box voting" : "no box voting");
      SCOPED_TRACE(member_vote_iou > 0 ? "voting inside members" : "no voting inside members");
      check_agreement_fusion(box_vote, member_vote_iou);
    }
}

void DetectorBundle::check_agreement_fusion(int box_vote, float member_vote_iou) {
  Member acf = acf_member();
  test::AlignedBlob a(assemble({acf, Member{ub_}}));
  BundleParams* p = a.section<BundleParams>(bundle_blob::kParams);
  p->fusion = static_cast<std::int32_t>(bundle_blob::Fusion::kAgreement);
  p->agree_iou = 0.3f;
  p->agree_weight = 0.5f;
  p->agree_box_vote = box_vote;
  p->member_vote_iou = member_vote_iou;
  a.reseal();
  DetectorModel m;
  ASSERT_EQ(m.open(a.data(), a.size()), Status::kOk) << m.error();
  ASSERT_EQ(m.fusion(), bundle_blob::Fusion::kAgreement);
  ASSERT_EQ(m.agreement().box_vote, box_vote == 1);
  ASSERT_EQ(m.agreement().member_vote_iou, member_vote_iou);
  for (const test::RgbImage* image : {&frame_, &crop_}) {
    const std::vector<Detection> raw = run(m, image->view(), false);
    std::vector<Candidate> c;
    for (std::size_t i = 0; i < raw.size(); ++i)
      c.push_back(Candidate{raw[i], (std::uint64_t(raw[i].member) << 32) | i});
    std::vector<std::uint8_t> scratch(c.size());
    const NmsParams own[2] = {m.member_nms_params(0), m.member_nms_params(1)};
    int n = fuse_by_agreement(c.data(), static_cast<int>(c.size()), own, 2, m.agreement(), scratch.data());
    NmsParams across = m.nms_params();  // each member's own NMS has settled its boxes already
    across.across_members_only = true;
    n = non_max_suppression(c.data(), n, across, scratch.data());
    std::vector<Detection> want;
    for (int i = 0; i < n; ++i) want.push_back(c[i].detection);
    const std::vector<Detection> got = run(m, image->view(), true);
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_TRUE(same_box(got[i].box, want[i].box)) << i;
      EXPECT_EQ(got[i].score, want[i].score) << i;
      EXPECT_EQ(got[i].member, want[i].member) << i;
    }
  }
  std::vector<std::uint8_t> buffer(Detector::arena_bytes(m, 640, 480));
  Detector d;
  ASSERT_EQ(d.init(m, 640, 480, buffer.data(), buffer.size()), Status::kOk);
  Detections found;
  test::AllocationScope scope;
  EXPECT_EQ(d.detect(frame_.view(), &found), Status::kOk);
  EXPECT_EQ(scope.allocations(), 0u);
}

// --- bad bundles -------------------------------------------------------------------------

class BadBundle : public DetectorBundle {
 protected:
  void SetUp() override {
    DetectorBundle::SetUp();
    tiny_ = test::read_bytes(test::data_path("fuzz/seeds/detector_3_trees.ubm"));
    ASSERT_FALSE(tiny_.empty());
  }
  // A valid two-member bundle of small blobs, opened as bytes to damage.
  test::AlignedBlob good() {
    return test::AlignedBlob(assemble({Member{tiny_}, Member{tiny_, 0.5f, 0.1f, 0.f, 2.f, 1.f, "half"}}));
  }
  std::string error_of(test::AlignedBlob& a, bool reseal = true) {
    if (reseal) a.reseal();
    return open_error(std::vector<std::uint8_t>(a.data(), a.data() + a.size()));
  }
  std::vector<std::uint8_t> tiny_;
};

#define EXPECT_ERROR_HAS(error, text) EXPECT_NE((error).find(text), std::string::npos) << (error)

TEST_F(BadBundle, TheGoodOneOpens) {
  test::AlignedBlob a = good();
  EXPECT_EQ(error_of(a), "");
}

TEST_F(BadBundle, MemberCountZeroOrAboveFour) {
  EXPECT_ERROR_HAS(open_error(assemble({}, 0)), "0 members, a bundle holds 1 to 4");
  const Member m{tiny_};
  EXPECT_ERROR_HAS(open_error(assemble({m, m, m, m, m})), "5 members, a bundle holds 1 to 4");
  EXPECT_EQ(open_error(assemble({m, m, m, m})), "");
  // Params and table disagreeing.
  EXPECT_ERROR_HAS(open_error(assemble({m, m}, 3)), "member table holds 2 entries but the params say 3");
}

TEST_F(BadBundle, MembersThatDisagreeOnChannelsOrScales) {
  // The grey upper-body model (a) and the LUV AcfInria: different colour channels.
  EXPECT_ERROR_HAS(open_error(assemble({Member{shipped("ubd_upperbody_a.ubm")}, Member{acf_}})),
                   "member 1 disagrees with member 0 on color_mode");
  // LBP channel (c) vs none (b).
  EXPECT_ERROR_HAS(open_error(assemble({Member{ub_}, Member{shipped("ubd_upperbody_c.ubm")}})), "on lbp");
  const auto per_octave = edit_params(acf_, [](detector_blob::DetectorParams* p) { p->per_octave = 4; });
  EXPECT_ERROR_HAS(open_error(assemble({Member{ub_}, Member{per_octave}})), "on per_octave (4 vs 8)");
  const auto approx = edit_params(acf_, [](detector_blob::DetectorParams* p) { p->approx = 3; });
  EXPECT_ERROR_HAS(open_error(assemble({Member{ub_}, Member{approx}})), "on approx");
  const auto lambda = edit_params(acf_, [](detector_blob::DetectorParams* p) { p->lambda_magnitude = 0.1f; });
  EXPECT_ERROR_HAS(open_error(assemble({Member{ub_}, Member{lambda}})), "on lambda_magnitude");
  const auto norm = edit_params(acf_, [](detector_blob::DetectorParams* p) { p->norm_radius = 3; });
  EXPECT_ERROR_HAS(open_error(assemble({Member{ub_}, Member{norm}})), "on norm_radius");
  // What members may differ in: window, stride, padding, trees, NMS.
  const auto other = edit_params(acf_, [](detector_blob::DetectorParams* p) {
    p->stride = 8;
    p->pad_h = 24;
    p->pad_w = 0;
    p->nms_overlap = 0.5f;
  });
  EXPECT_EQ(open_error(assemble({Member{ub_}, Member{other}})), "");
}

TEST_F(BadBundle, TruncatedOrDamagedMembers) {
  // A member cut short: the member table says more bytes than its section holds.
  {
    test::AlignedBlob a = good();
    std::size_t n = 0;
    BundleMember* t = a.section<BundleMember>(bundle_blob::kMembers, &n);
    t[1].size += 64;
    EXPECT_ERROR_HAS(error_of(a), "member 1: 1152 bytes at offset 1088 run past the 2176-byte member section");
  }
  // A member whose own header disagrees with its size in the table (its bytes truncated).
  {
    test::AlignedBlob a = good();
    a.section<BundleMember>(bundle_blob::kMembers)[0].size -= 64;
    EXPECT_ERROR_HAS(error_of(a), "member 0: blob: header says 1088 bytes but 1024 are present");
  }
  // A byte of a member's trees flipped and only the bundle's CRC redone: the member's own CRC catches it.
  {
    test::AlignedBlob a = good();
    std::uint8_t* blobs = a.section<std::uint8_t>(bundle_blob::kMemberBlobs);
    blobs[1088 + 700] ^= 0x40;
    EXPECT_ERROR_HAS(error_of(a), "member 1: blob: CRC mismatch");
  }
  // A member that is not a detector blob (a bundle inside a bundle is not one either).
  EXPECT_ERROR_HAS(open_error(assemble({Member{tiny_}, Member{assemble({Member{tiny_}})}})),
                   "member 1: blob: model kind 3, expected 1");
  // Misaligned, overlapping, out-of-order members.
  {
    test::AlignedBlob a = good();
    a.section<BundleMember>(bundle_blob::kMembers)[1].offset -= 32;
    EXPECT_ERROR_HAS(error_of(a), "member 1: offset 1056 is not a multiple of 64");
  }
  {
    test::AlignedBlob a = good();
    a.section<BundleMember>(bundle_blob::kMembers)[1].offset = 64;
    EXPECT_ERROR_HAS(error_of(a), "member 1: offset 64 overlaps the previous member");
  }
  {
    test::AlignedBlob a = good();
    a.section<BundleMember>(bundle_blob::kMembers)[1].offset = std::numeric_limits<std::uint64_t>::max() - 63;
    EXPECT_ERROR_HAS(error_of(a), "run past");
  }
  // The whole bundle truncated anywhere, or its CRC broken: refused, never read past the end.
  test::AlignedBlob a = good();
  for (std::size_t cut = 0; cut < a.size(); cut += 64) {
    const std::string e = open_error(std::vector<std::uint8_t>(a.data(), a.data() + cut));
    EXPECT_NE(e, "") << cut;
  }
  a.data()[a.size() - 100] ^= 1;
  EXPECT_ERROR_HAS(error_of(a, false), "bundle: blob: CRC mismatch");
}

TEST_F(BadBundle, NonFiniteOrOutOfRangeMappingAndCalibration) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  struct Case {
    const char* what;
    void (*edit)(BundleMember*, float, float);
    const char* message;
  };
  const Case cases[] = {
      {"scale NaN", [](BundleMember* e, float n, float) { e->score_scale = n; },
       "member 1: score calibration (scale nan"},
      {"offset inf", [](BundleMember* e, float, float i) { e->score_offset = i; }, "offset inf) is not finite"},
      {"offset -inf", [](BundleMember* e, float, float i) { e->score_offset = -i; }, "is not finite"},
      {"scale 0", [](BundleMember* e, float, float) { e->score_scale = 0; }, "scale must be > 0"},
      {"scale < 0", [](BundleMember* e, float, float) { e->score_scale = -1; }, "scale must be > 0"},
      {"side NaN", [](BundleMember* e, float n, float) { e->side_per_h = n; },
       "box mapping (nan, 0.1, 0) is not finite"},
      {"top inf", [](BundleMember* e, float, float i) { e->top_per_h = i; }, "is not finite"},
      {"dx NaN", [](BundleMember* e, float n, float) { e->dx_per_w = n; }, "is not finite"},
      {"side 0", [](BundleMember* e, float, float) { e->side_per_h = 0; }, "out of range"},
      {"top huge", [](BundleMember* e, float, float) { e->top_per_h = 1e9f; }, "out of range"},
      {"label", [](BundleMember* e, float, float) { e->label[0] = 'A'; }, "member 1: label is not [a-z0-9_]*"},
      {"label unterminated", [](BundleMember* e, float, float) { std::memset(e->label, 'a', sizeof e->label); },
       "label"},
      {"reserved", [](BundleMember* e, float, float) { e->reserved[2] = 1; }, "member 1: reserved fields"},
  };
  for (const Case& c : cases) {
    test::AlignedBlob a = good();
    c.edit(&a.section<BundleMember>(bundle_blob::kMembers)[1], nan, inf);
    EXPECT_ERROR_HAS(error_of(a), c.message) << c.what;
  }
  // Bundle-level NMS parameters.
  test::AlignedBlob a = good();
  a.section<BundleParams>(bundle_blob::kParams)->nms_overlap = nan;
  EXPECT_ERROR_HAS(error_of(a), "bundle: NMS parameters invalid");
  test::AlignedBlob b = good();
  b.section<BundleParams>(bundle_blob::kParams)->reserved[5] = 5;
  EXPECT_ERROR_HAS(error_of(b), "bundle: reserved parameter fields");
  // Fusion: a known kind, and agreement parameters exactly when the kind uses them.
  test::AlignedBlob c = good();
  c.section<BundleParams>(bundle_blob::kParams)->fusion = 2;
  EXPECT_ERROR_HAS(error_of(c), "bundle: unknown fusion 2");
  test::AlignedBlob d = good();
  d.section<BundleParams>(bundle_blob::kParams)->agree_iou = 0.3f;
  EXPECT_ERROR_HAS(error_of(d), "union fusion with agreement parameters set");
  for (float iou : {0.f, 1.5f, nan}) {
    test::AlignedBlob e = good();
    BundleParams* p = e.section<BundleParams>(bundle_blob::kParams);
    p->fusion = static_cast<std::int32_t>(bundle_blob::Fusion::kAgreement);
    p->agree_iou = iou;
    p->agree_weight = 0.5f;
    EXPECT_ERROR_HAS(error_of(e), "agreement fusion needs iou in (0, 1]") << iou;
  }
  for (float weight : {-1.f, inf, nan}) {
    test::AlignedBlob e = good();
    BundleParams* p = e.section<BundleParams>(bundle_blob::kParams);
    p->fusion = static_cast<std::int32_t>(bundle_blob::Fusion::kAgreement);
    p->agree_iou = 0.3f;
    p->agree_weight = weight;
    EXPECT_ERROR_HAS(error_of(e), "agreement fusion needs") << weight;
  }
  test::AlignedBlob f = good();
  BundleParams* p = f.section<BundleParams>(bundle_blob::kParams);
  p->fusion = static_cast<std::int32_t>(bundle_blob::Fusion::kAgreement);
  p->agree_iou = 0.3f;
  p->agree_weight = 0.5f;
  EXPECT_EQ(error_of(f), std::string()) << "a valid agreement bundle opens";
  p->agree_box_vote = 1;
  EXPECT_EQ(error_of(f), std::string()) << "a valid agreement bundle with box voting opens";
  p->agree_box_vote = 2;
  EXPECT_ERROR_HAS(error_of(f), "bundle: agreement box vote is 2 (0 or 1)");
  test::AlignedBlob g = good();
  g.section<BundleParams>(bundle_blob::kParams)->agree_box_vote = 1;
  EXPECT_ERROR_HAS(error_of(g), "union fusion with agreement parameters set");
  p->agree_box_vote = 1;
  p->member_vote_iou = 0.5f;
  EXPECT_EQ(error_of(f), std::string()) << "voting inside members opens";
  for (float iou : {-0.1f, 1.5f, nan}) {
    p->member_vote_iou = iou;
    EXPECT_ERROR_HAS(error_of(f), "bundle: member vote IoU") << iou;
  }
  test::AlignedBlob h = good();
  h.section<BundleParams>(bundle_blob::kParams)->member_vote_iou = 0.5f;
  EXPECT_ERROR_HAS(error_of(h), "member vote 0.5; all must be 0");
}

TEST_F(BadBundle, PlainBlobMessagesAreUnchanged) {
  // The plain detector's own messages reach the caller as they are (no bundle prefix).
  std::vector<std::uint8_t> wrong_kind = tiny_;
  wrong_kind[12] = 2;
  EXPECT_ERROR_HAS(open_error(wrong_kind), "blob: model kind 2, expected 1");
  EXPECT_ERROR_HAS(open_error(std::vector<std::uint8_t>(tiny_.begin(), tiny_.begin() + 10)),
                   "smaller than the 64-byte header");
}

}  // namespace
}  // namespace ubd
