// The detector model view over the shipped AcfInria blob: parameters as imported, and every
// kind of damage rejected with its own message (truncation at every section boundary,
// flipped bytes, wrong magic/version/kind, huge counts, out-of-range feature ids, broken
// trees). Damage that keeps the CRC valid is forged by recomputing the CRC, so the model
// view's own checks are exercised, not only the container's checksum.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "engine/blob/blob_format.h"
#include "engine/blob/blob_reader.h"
#include "engine/blob/crc32.h"
#include "engine/detect/detector_model.h"
#include "tests/support/aligned_blob.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

using detector_blob::DetectorParams;
using detector_blob::FeatureRef;

std::vector<std::uint8_t> shipped_blob() { return test::read_bytes(test::data_path("../models/shipped/acfinria.ubm")); }

std::string open_error(test::AlignedBlob& b, std::size_t size) {
  DetectorModel m;
  const Status s = m.open(b.data(), size);
  if (s == Status::kOk) return "";
  EXPECT_EQ(s, Status::kBadModel);
  EXPECT_FALSE(m.valid());
  return m.error();
}

class DetectorModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    bytes_ = shipped_blob();
    ASSERT_FALSE(bytes_.empty()) << "models/shipped/acfinria.ubm missing";
  }
  std::vector<std::uint8_t> bytes_;
};

TEST_F(DetectorModelTest, ShippedAcfInriaHasTheToolboxParameters) {
  test::AlignedBlob b(bytes_);
  DetectorModel m;
  ASSERT_EQ(m.open(b.data(), b.size()), Status::kOk) << m.error();
  const DetectorParams& p = m.params();
  EXPECT_EQ(p.model_h, 100);
  EXPECT_EQ(p.model_w, 41);
  EXPECT_EQ(p.padded_h, 128);
  EXPECT_EQ(p.padded_w, 64);
  EXPECT_EQ(p.stride, 4);
  EXPECT_EQ(p.shrink, 4);
  EXPECT_EQ(m.tree_count(), 2048);
  EXPECT_EQ(m.nodes_per_tree(), 7);
  EXPECT_EQ(p.tree_depth, 2);
  EXPECT_EQ(m.channel_config().channel_count(), 10);
  const PyramidConfig pc = m.pyramid_config();
  EXPECT_EQ(pc.per_octave, 8);
  EXPECT_EQ(pc.approx, 7);
  EXPECT_EQ(pc.pad_h, 16);
  EXPECT_EQ(pc.pad_w, 12);
  EXPECT_EQ(pc.min_h, 100);
  EXPECT_EQ(pc.min_w, 41);
  EXPECT_FLOAT_EQ(pc.lambda_color, 0.f);
  EXPECT_FLOAT_EQ(pc.lambda_magnitude, 0.11579f);
  EXPECT_FLOAT_EQ(pc.lambda_histogram, 0.11579f);
  EXPECT_EQ(p.nms_type, static_cast<int>(detector_blob::NmsType::kGreedyMax));
  EXPECT_EQ(p.nms_overlap_kind, static_cast<int>(detector_blob::NmsOverlap::kMin));
  EXPECT_FLOAT_EQ(p.nms_overlap, 0.65f);
  for (int t = 0; t < m.tree_count(); ++t) ASSERT_EQ(m.stage_thresholds()[t], -1.f);
  // The model is used in place: its arrays point into the caller's bytes.
  EXPECT_GE(reinterpret_cast<const std::uint8_t*>(m.thresholds()), b.data());
  EXPECT_LT(reinterpret_cast<const std::uint8_t*>(m.thresholds()), b.data() + b.size());
}

TEST_F(DetectorModelTest, TruncationAtEverySectionBoundaryIsRejected) {
  test::AlignedBlob b(bytes_);
  BlobReader r;
  ASSERT_EQ(r.open(b.data(), b.size(), blob::kKindDetector), Status::kOk);
  std::vector<std::size_t> cuts = {0, 1, 63, 64, 65, 64 + 32 * static_cast<std::size_t>(r.section_count())};
  for (int i = 0; i < r.section_count(); ++i) {
    const BlobSection s = r.section_at(i);
    const std::size_t start = static_cast<std::size_t>(s.data - b.data());
    for (std::size_t cut : {start - 1, start, start + 1, start + s.bytes - 1, start + s.bytes}) cuts.push_back(cut);
  }
  cuts.push_back(b.size() - 1);
  for (std::size_t cut : cuts) {
    if (cut >= b.size()) continue;
    const std::string e = open_error(b, cut);
    EXPECT_FALSE(e.empty()) << "truncated at " << cut << " accepted";
    if (cut >= 64) {
      EXPECT_NE(e.find("truncated"), std::string::npos) << cut << ": " << e;
    }
  }
}

TEST_F(DetectorModelTest, FlippedBytesInEverySectionAreRejected) {
  BlobReader r;
  test::AlignedBlob probe(bytes_);
  ASSERT_EQ(r.open(probe.data(), probe.size(), blob::kKindDetector), Status::kOk);
  for (int i = 0; i < r.section_count(); ++i) {
    const BlobSection s = r.section_at(i);
    const std::size_t start = static_cast<std::size_t>(s.data - probe.data());
    for (std::size_t at : {start, start + s.bytes / 2, start + s.bytes - 1}) {
      test::AlignedBlob b(bytes_);
      b.data()[at] ^= 0x5A;
      const std::string e = open_error(b, b.size());
      EXPECT_NE(e.find("CRC mismatch"), std::string::npos) << "section " << i << " byte " << at << ": " << e;
    }
  }
  for (std::size_t at : {std::size_t{30}, std::size_t{70}, std::size_t{100}}) {  // count, table
    test::AlignedBlob b(bytes_);
    b.data()[at] ^= 0x01;
    EXPECT_FALSE(open_error(b, b.size()).empty()) << "byte " << at;
  }
}

TEST_F(DetectorModelTest, WrongMagicVersionKind) {
  {
    test::AlignedBlob b(bytes_);
    b.data()[3] = 'x';
    EXPECT_NE(open_error(b, b.size()).find("bad magic"), std::string::npos);
  }
  {
    test::AlignedBlob b(bytes_);
    b.data()[8] = 9;
    EXPECT_NE(open_error(b, b.size()).find("format version 9"), std::string::npos);
  }
  {
    test::AlignedBlob b(bytes_);
    b.data()[12] = static_cast<std::uint8_t>(blob::kKindPoseClassifier);
    EXPECT_NE(open_error(b, b.size()).find("model kind 2, expected 1"), std::string::npos);
  }
}

TEST_F(DetectorModelTest, HugeCountsAreRejected) {
  // Section table entry 2 (thresholds): count = 2^62 elements, CRC forged.
  test::AlignedBlob b(bytes_);
  const std::uint64_t huge = std::uint64_t{1} << 62;
  std::memcpy(b.data() + 64 + 32 * 2 + 16, &huge, 8);
  b.reseal();
  EXPECT_NE(open_error(b, b.size()).find("do not fit"), std::string::npos);
  // A smaller count that fits but disagrees with the tree count.
  test::AlignedBlob c(bytes_);
  std::uint64_t fewer = 2048 * 7 - 1;
  std::memcpy(c.data() + 64 + 32 * 2 + 16, &fewer, 8);
  c.reseal();
  EXPECT_NE(open_error(c, c.size()).find("expected 2048 trees x 7"), std::string::npos) << open_error(c, c.size());
  // Tree count in the parameters far beyond the sections.
  test::AlignedBlob d(bytes_);
  d.section<DetectorParams>(detector_blob::kParams)->tree_count = 1 << 30;
  d.reseal();
  EXPECT_NE(open_error(d, d.size()).find("trees out of range"), std::string::npos);
}

TEST_F(DetectorModelTest, OutOfRangeFeatureIdsAreRejected) {
  struct Case {
    FeatureRef ref;
    const char* what;
  };
  for (const Case& c : {Case{{10, 0, 0, 0}, "channel 10"}, Case{{0, 32, 0, 0}, "row 32"}, Case{{0, 0, 16, 0}, "col 16"},
                        Case{{65535, 65535, 65535, 0}, "channel 65535"}}) {
    test::AlignedBlob b(bytes_);
    b.section<FeatureRef>(detector_blob::kFeatures)[7 * 100 + 1] = c.ref;  // tree 100, node 1 (a split)
    b.reseal();
    const std::string e = open_error(b, b.size());
    EXPECT_NE(e.find("outside 10 x 32 x 16"), std::string::npos) << c.what << ": " << e;
    EXPECT_NE(e.find(c.what), std::string::npos) << e;
  }
}

TEST_F(DetectorModelTest, BrokenTreesAndParametersAreRejected) {
  auto expect = [&](void (*edit)(test::AlignedBlob&), const char* message) {
    test::AlignedBlob b(bytes_);
    edit(b);
    b.reseal();
    const std::string e = open_error(b, b.size());
    EXPECT_NE(e.find(message), std::string::npos) << message << " <- " << e;
  };
  // Tree 5's root made a well-formed leaf (no feature, no threshold): valid as a general tree only.
  expect(
      [](test::AlignedBlob& b) {
        b.section<std::uint32_t>(detector_blob::kChildren)[7 * 5] = 0;
        b.reseal();  // section() reads through the container, which checks the CRC
        b.section<FeatureRef>(detector_blob::kFeatures)[7 * 5] = FeatureRef{0, 0, 0, 0};
        b.reseal();
        b.section<float>(detector_blob::kThresholds)[7 * 5] = 0.f;
      },
      "not a complete depth-2 tree");
  expect([](test::AlignedBlob& b) { b.section<std::uint32_t>(detector_blob::kChildren)[7 * 5 + 1] = 6; },
         "child index 6");
  expect([](test::AlignedBlob& b) { b.section<std::uint32_t>(detector_blob::kChildren)[7 * 5 + 2] = 1; },
         "child index 1");
  expect([](test::AlignedBlob& b) { b.section<float>(detector_blob::kThresholds)[7 * 9] = NAN; },
         "threshold not finite");
  expect([](test::AlignedBlob& b) { b.section<float>(detector_blob::kValues)[7 * 9 + 4] = INFINITY; },
         "value inf not finite");
  expect([](test::AlignedBlob& b) { b.section<float>(detector_blob::kStageThresholds)[3] = NAN; },
         "cascade threshold is NaN");
  // Finite but beyond any boosted leaf: a few of them would sum to an infinite score.
  expect([](test::AlignedBlob& b) { b.section<float>(detector_blob::kValues)[7 * 9 + 4] = 3e38f; },
         "not finite within +-10000");
  expect([](test::AlignedBlob& b) { b.section<float>(detector_blob::kValues)[7 * 9 + 6] = -2e4f; },
         "leaf 6: value -20000");
  // Leaves carry no feature and no threshold; every feature's reserved field is zero.
  expect([](test::AlignedBlob& b) { b.section<float>(detector_blob::kThresholds)[7 * 9 + 3] = 0.5f; },
         "leaf 3: feature or threshold not zero");
  expect([](test::AlignedBlob& b) { b.section<FeatureRef>(detector_blob::kFeatures)[7 * 9 + 5].row = 1; },
         "leaf 5: feature or threshold not zero");
  expect([](test::AlignedBlob& b) { b.section<FeatureRef>(detector_blob::kFeatures)[7 * 9 + 1].reserved = 2; },
         "tree 9 node 1: reserved feature field");
  expect([](test::AlignedBlob& b) { b.section<DetectorParams>(detector_blob::kParams)->lambda_histogram = 3.9e37f; },
         "lambdas (0, 0.11579, 3.9e+37, 0.11579) not finite within +-4");
  expect([](test::AlignedBlob& b) { b.section<DetectorParams>(detector_blob::kParams)->stride = 6; }, "stride 6");
  expect([](test::AlignedBlob& b) { b.section<DetectorParams>(detector_blob::kParams)->shrink = 0; }, "shrink 0");
  expect([](test::AlignedBlob& b) { b.section<DetectorParams>(detector_blob::kParams)->padded_h = 90; },
         "padded window");
  expect([](test::AlignedBlob& b) { b.section<DetectorParams>(detector_blob::kParams)->reserved[3] = 1; }, "reserved");
  expect([](test::AlignedBlob& b) { b.section<DetectorParams>(detector_blob::kParams)->nms_overlap = 2.f; }, "NMS");
  expect([](test::AlignedBlob& b) { b.section<DetectorParams>(detector_blob::kParams)->orient_bins = -1; },
         "channel set");
  // The pyramid supports at most PyramidConfig::kMaxOctaveUp (2) octaves up: a blob asking for
  // more is refused at open, by name, instead of failing every frame with kBadConfig.
  expect([](test::AlignedBlob& b) { b.section<DetectorParams>(detector_blob::kParams)->octave_up = 3; },
         "octave_up 3 out of range 0..2");
  expect([](test::AlignedBlob& b) { b.section<DetectorParams>(detector_blob::kParams)->octave_up = -1; },
         "octave_up -1 out of range 0..2");
  expect([](test::AlignedBlob& b) { b.section<DetectorParams>(detector_blob::kParams)->per_octave = 65; },
         "pyramid (65 per octave");
  // With the depth-2 flag cleared the same trees are valid general trees.
  test::AlignedBlob g(bytes_);
  g.section<DetectorParams>(detector_blob::kParams)->tree_depth = 0;
  g.reseal();
  EXPECT_EQ(open_error(g, g.size()), "");
}

}  // namespace
}  // namespace ubd
