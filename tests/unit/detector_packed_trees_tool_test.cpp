// The detector's packed scans of deeper trees: a depth-3 (and a depth-4) blob written by the
// trainer's exporter (models/trainer/detector_export.cpp: splits in level order, then the leaves,
// tree_depth 0) gives the same detections, bit for bit and in the same order, on the packed fast
// path as on the general walk (DetectorLimits::packed_trees = false), on every ISA; the tree
// thresholds are channel values of the sample image's own pyramid, so the cascade cuts real data.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "engine/detect/detector.h"
#include "models/format/detector_blob.h"
#include "models/trainer/detector_export.h"
#include "models/trainer/window_features.h"
#include "models/trainer/window_geometry.h"
#include "simd/isa.h"
#include "tests/support/aligned_blob.h"
#include "tests/support/isa_under_test.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

using train::BoostedModel;
using train::BoostedTree;

constexpr int kTrees = 96;

// Random complete trees of `depth` over the window's features; thresholds 0 until
// draw_thresholds() gives them values.
BoostedModel random_model(int depth, int features, std::mt19937& rng) {
  BoostedModel m;
  m.feature_count = features;
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  for (int t = 0; t < kTrees; ++t) {
    BoostedTree tree;
    tree.depth = depth;
    for (int n = 0; n < tree.splits(); ++n) tree.feature[n] = static_cast<int>(rng() % static_cast<unsigned>(features));
    for (int l = 0; l < tree.leaves(); ++l) tree.leaf[l] = unit(rng) * 2.f - 1.f + 0.02f;
    m.trees.push_back(tree);
  }
  return m;
}

struct Opened {
  std::vector<std::uint8_t> bytes;
  test::AlignedBlob blob;
  DetectorModel model;
};

::testing::AssertionResult open_exported(const BoostedModel& m, const ChannelConfig& ch, const train::WindowGeometry& g,
                                         Opened* out) {
  std::string error;
  out->bytes = build_detector_blob(train::export_detector(m, ch, g), &error);
  if (out->bytes.empty()) return ::testing::AssertionFailure() << error;
  out->blob.assign(out->bytes);
  if (out->model.open(out->blob.data(), out->blob.size()) != Status::kOk)
    return ::testing::AssertionFailure() << out->model.error();
  return ::testing::AssertionSuccess();
}

struct Run {
  std::vector<std::uint8_t> arena;
  Detector detector;
  std::vector<Detection> found;
};

DetectorLimits limits(bool packed) {
  DetectorLimits l;
  l.max_candidates = 1 << 18;  // random trees pass far more windows than a trained model
  l.packed_trees = packed;
  return l;
}

::testing::AssertionResult detect(const DetectorModel& model, const test::RgbImage& image, bool packed, Run* run) {
  run->arena.assign(Detector::arena_bytes(model, image.width, image.height, limits(packed)), 0);
  if (run->arena.empty()) return ::testing::AssertionFailure() << "arena_bytes 0";
  if (const Status s = run->detector.init(model, image.width, image.height, run->arena.data(), run->arena.size(),
                                          limits(packed));
      s != Status::kOk)
    return ::testing::AssertionFailure() << "init: " << status_message(s);
  Detections d;
  DetectOptions options;
  options.nms = false;  // every passing window, not only NMS's winners
  if (const Status s = run->detector.detect(image.view(), &d, options); s != Status::kOk)
    return ::testing::AssertionFailure() << "detect: " << status_message(s);
  run->found.assign(d.items, d.items + d.count);
  return ::testing::AssertionSuccess();
}

void expect_same_detections(const std::vector<Detection>& a, const std::vector<Detection>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(test::float_bits(a[i].score), test::float_bits(b[i].score)) << what << " detection " << i;
    EXPECT_EQ(std::memcmp(&a[i].box, &b[i].box, sizeof(Box)), 0) << what << " detection " << i;
  }
}

void exported_blob_scans_alike(int depth) {
  SCOPED_TRACE("depth " + std::to_string(depth));
  const train::WindowGeometry g = train::window_geometry(train::WindowShape::kUpperBody);
  const ChannelConfig ch;
  const int cells_h = g.cells_h(), cells_w = g.cells_w();
  std::mt19937 rng(static_cast<unsigned>(depth) * 7919u);
  BoostedModel m = random_model(depth, ch.channel_count() * cells_h * cells_w, rng);
  test::RgbImage image;
  ASSERT_TRUE(test::read_ppm(test::data_path("golden/test640x480.ppm"), &image));

  // The model's own pyramid of the image, then thresholds drawn from it: each split's feature in
  // a random window of a random level.
  Opened draft;
  ASSERT_TRUE(open_exported(m, ch, g, &draft));
  Run probe;
  ASSERT_TRUE(detect(draft.model, image, false, &probe));
  const Pyramid& pyramid = probe.detector.pyramid();
  ASSERT_GT(pyramid.level_count(), 0);
  for (BoostedTree& tree : m.trees) {
    const ConstChannelPlanes& planes = pyramid.level(static_cast<int>(rng() % pyramid.level_count())).channels;
    const int wr = static_cast<int>(rng() % static_cast<unsigned>(planes.height - cells_h + 1));
    const int wc = static_cast<int>(rng() % static_cast<unsigned>(planes.width - cells_w + 1));
    for (int n = 0; n < tree.splits(); ++n) {
      const train::FeaturePosition f = train::feature_position(tree.feature[n], cells_h, cells_w);
      tree.threshold[n] = planes.at(f.channel, wr + f.row, wc + f.col);
    }
  }
  Opened exported;
  ASSERT_TRUE(open_exported(m, ch, g, &exported));
  ASSERT_EQ(exported.model.member(0).params().tree_depth, 0);
  ASSERT_EQ(exported.model.nodes_per_tree(), (2 << depth) - 1);

  test::RestoreIsa restore;
  for (Isa isa : kAllIsas) {
    if (!isa_available(isa)) continue;
    ASSERT_TRUE(force_isa(isa));
    Run general, packed;
    ASSERT_TRUE(detect(exported.model, image, false, &general));
    ASSERT_TRUE(detect(exported.model, image, true, &packed));
    EXPECT_NE(general.arena.size(), packed.arena.size()) << "the packed member has tables of its own";
    EXPECT_GT(general.found.size(), 10u) << "the test model rejects (nearly) everything";
    EXPECT_LT(general.found.size(), 100000u) << "the test model accepts (nearly) everything";
    expect_same_detections(packed.found, general.found, isa_name(isa));
    std::printf("[depth %d, %s] %zu windows pass\n", depth, isa_name(isa), general.found.size());
  }
}

TEST(DetectorPackedTrees, ExportedDepth3BlobDetectsAsTheGeneralWalk) { exported_blob_scans_alike(3); }

TEST(DetectorPackedTrees, ExportedDepth4BlobDetectsAsTheGeneralWalk) { exported_blob_scans_alike(4); }

}  // namespace
}  // namespace ubd
