// A tiny but real training run (shared/data crops and negatives; skipped without them):
// the same seed gives a byte-identical blob for any thread count, the blob is accepted by
// the engine, and a different seed gives a different model.
#include <gtest/gtest.h>

#include <functional>

#include "engine/detect/detector_model.h"
#include "models/format/detector_blob.h"
#include "models/trainer/trainer.h"
#include "tests/support/test_data.h"

namespace ubd::train {
namespace {

TrainerConfig tiny(const std::string& pos, const std::string& neg, int threads, std::uint64_t seed) {
  TrainerConfig c;
  c.positives_dir = pos;
  c.negatives_dir = neg;
  variant_channels('c', &c.channels);  // every channel kind: LUV, M, H, LBP
  c.max_positive_images = 24;          // x 6 augmentations = 144 positives
  c.max_negative_images = 10;
  c.rounds = {4, 16};  // one bootstrapping round
  c.initial_negatives = 300;
  c.negatives_per_image = 10;
  c.min_positives = 100;
  c.threads = threads;
  c.seed = seed;
  return c;
}

std::vector<std::uint8_t> train_blob(const TrainerConfig& c, TrainReport* report) {
  DetectorModelData model;
  std::string err;
  EXPECT_TRUE(train_detector(c, &model, report, &err)) << err;
  std::vector<std::uint8_t> blob = build_detector_blob(model, &err);
  EXPECT_FALSE(blob.empty()) << err;
  return blob;
}

// A config's run without and with a change (`config(threads, changed)`), the changed one on 2
// and on 1 threads, which must give the same bytes.
struct ChangedRuns {
  std::vector<std::uint8_t> plain, changed;
  TrainReport plain_report, changed_report;
};
ChangedRuns plain_and_changed(const std::function<TrainerConfig(int threads, bool changed)>& config) {
  ChangedRuns r;
  TrainReport one_thread;
  r.plain = train_blob(config(2, false), &r.plain_report);
  r.changed = train_blob(config(2, true), &r.changed_report);
  EXPECT_FALSE(r.changed.empty());
  EXPECT_EQ(r.changed, train_blob(config(1, true), &one_thread)) << "same seed, different thread count: blobs differ";
  EXPECT_EQ(r.changed_report.rounds.size(), 2u);
  EXPECT_EQ(r.plain_report.rounds.size(), 2u);
  return r;
}

TEST(TrainerDeterminism, SameSeedSameBytes) {
  const std::string pos = ubd::test::shared_path("data/inria_pos");
  const std::string neg = ubd::test::shared_path("data/negatives");
  if (pos.empty() || neg.empty()) GTEST_SKIP() << "../shared/data not present";
  TrainReport r1, r2, r3;
  const auto a = train_blob(tiny(pos, neg, 2, 7), &r1);
  const auto b = train_blob(tiny(pos, neg, 1, 7), &r2);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b) << "same seed, different thread count: blobs differ";
  EXPECT_EQ(r1.positives, 144);
  ASSERT_EQ(r1.rounds.size(), 2u);
  EXPECT_GT(r1.rounds[0].mined, 0) << "a 4-tree model must have false positives to mine";
  EXPECT_GT(r1.rounds[0].mined_parts, 0) << "and person parts at the wrong place or scale";

  DetectorModel m;
  ASSERT_EQ(m.open(a.data(), a.size()), Status::kOk) << m.error();
  EXPECT_EQ(m.tree_count(), 16);
  EXPECT_EQ(m.params().model_h, 40);
  EXPECT_EQ(m.params().padded_w, 64);
  EXPECT_EQ(m.channel_config().channel_count(), 11);
  // The training positives mostly pass the calibrated cascade.
  EXPECT_GE(r1.training_positive_recall, 0.95);

  const auto c = train_blob(tiny(pos, neg, 2, 8), &r3);
  EXPECT_NE(a, c) << "a different seed should sample different negatives";
}

TEST(TrainerDeterminism, StreetNegativesAndEdgeCutsSameSeedSameBytes) {
  const std::string pos = ubd::test::shared_path("data/inria_pos");
  const std::string neg = ubd::test::shared_path("data/negatives");
  const std::string street = ubd::test::shared_path("data/camvid");
  if (pos.empty() || neg.empty() || street.empty()) GTEST_SKIP() << "../shared/data not present";
  auto config = [&](int threads) {
    TrainerConfig c = tiny(pos, neg, threads, 7);
    c.street_negatives_dir = street;
    c.max_street_images = 6;
    c.street_initial_negatives = 200;
    c.edge_cut_fraction = 0.5;
    c.near_miss_negatives = true;
    c.edge_cut_part_fraction = 0.5;
    return c;
  };
  TrainReport r1, r2;
  const auto a = train_blob(config(2), &r1);
  const auto b = train_blob(config(1), &r2);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b) << "same seed, different thread count: blobs differ";
  EXPECT_EQ(r1.street_images, 6);
  EXPECT_GT(r1.street_negatives, 150);
  EXPECT_GT(r1.edge_cut_positives, 40);
  EXPECT_EQ(r1.positives, 144 + r1.edge_cut_positives);
  // Torso, legs, 6 nested, 3 near-miss squares per crop, and cut copies of about half of them.
  EXPECT_GT(r1.edge_cut_parts, 24 * 11 / 2 - 40);
  EXPECT_LT(r1.edge_cut_parts, 24 * 11 / 2 + 40);
  EXPECT_EQ(r1.part_negatives, 24 * (2 + 6 + 3) + r1.edge_cut_parts);
  EXPECT_GT(r1.rounds[0].mined_street, 0);
}

// Person parts mined also on frame-cut copies of the crops (TrainerConfig::frame_cut_part_mining):
// more mistakes found, the same bytes for any thread count, a different model.
TEST(TrainerDeterminism, FrameCutPartMiningFindsMoreSameBytes) {
  const std::string pos = ubd::test::shared_path("data/inria_pos");
  const std::string neg = ubd::test::shared_path("data/negatives");
  if (pos.empty() || neg.empty()) GTEST_SKIP() << "../shared/data not present";
  auto config = [&](int threads, bool cut) {
    TrainerConfig c = tiny(pos, neg, threads, 7);
    c.frame_cut_part_mining = cut;
    return c;
  };
  const ChangedRuns runs = plain_and_changed(config);
  const TrainReport &plain_report = runs.plain_report, &r1 = runs.changed_report;
  ASSERT_EQ(r1.rounds.size(), 2u);
  EXPECT_EQ(plain_report.rounds[0].mined_cut_parts, 0);
  EXPECT_GT(r1.rounds[0].mined_cut_parts, 0) << "a 4-tree model errs on people cut by the frame";
  EXPECT_LE(r1.rounds[0].mined_cut_parts, 24 * TrainerConfig{}.parts_per_crop);
  // The whole crops' mining is the plain run's (same first model); the cut crops' comes on top.
  EXPECT_EQ(r1.rounds[0].mined_parts, plain_report.rounds[0].mined_parts);
  EXPECT_NE(runs.changed, runs.plain);
  // A lower IoU bound on the cut crops mines no more than the default's.
  TrainerConfig strict = config(2, true);
  strict.frame_cut_part_max_iou = 0.2;
  TrainReport r3;
  train_blob(strict, &r3);
  ASSERT_EQ(r3.rounds.size(), 2u);
  EXPECT_LE(r3.rounds[0].mined_cut_parts, r1.rounds[0].mined_cut_parts);
  EXPECT_EQ(r3.rounds[0].mined_parts, r1.rounds[0].mined_parts);
}

TEST(TrainerMining, MarginMinesWindowsTheCascadeNarrowlyRejects) {
  const std::string pos = ubd::test::shared_path("data/inria_pos");
  const std::string neg = ubd::test::shared_path("data/negatives");
  if (pos.empty() || neg.empty()) GTEST_SKIP() << "../shared/data not present";
  TrainerConfig c = tiny(pos, neg, 2, 7);
  c.rounds = {16, 16};
  c.negatives_per_image = 200;  // not the limit: what passes the (lowered) cascade is
  TrainReport strict, lenient;
  train_blob(c, &strict);
  c.mining_margin = 3.f;
  train_blob(c, &lenient);
  ASSERT_EQ(strict.rounds.size(), 2u);
  ASSERT_EQ(lenient.rounds.size(), 2u);
  // The first round's model is the same; only the scan's thresholds differ.
  EXPECT_EQ(strict.rounds[0].last_error, lenient.rounds[0].last_error);
  EXPECT_GT(lenient.rounds[0].mined, strict.rounds[0].mined);
  EXPECT_GE(lenient.rounds[0].mined_parts, strict.rounds[0].mined_parts);
}

// Mining the person-free images also upscaled and mirrored (TrainerConfig::negative_upscales,
// mirror_negative_images): more false positives found than on the originals alone, the same
// bytes for any thread count, and bad factors refused with a message.
TEST(TrainerDeterminism, UpscaledAndMirroredNegativeMiningFindsMoreSameBytes) {
  const std::string pos = ubd::test::shared_path("data/inria_pos");
  const std::string neg = ubd::test::shared_path("data/negatives");
  if (pos.empty() || neg.empty()) GTEST_SKIP() << "../shared/data not present";
  auto config = [&](int threads, bool augmented) {
    TrainerConfig c = tiny(pos, neg, threads, 3);
    c.negatives_per_image = 200;  // large, so that the count mined says how many the scans found
    c.parts_per_crop = 0;
    if (augmented) c.negative_upscales = {1.0, 2.0}, c.mirror_negative_images = true;
    return c;
  };
  const ChangedRuns runs = plain_and_changed(config);
  ASSERT_EQ(runs.changed_report.rounds.size(), 2u);
  ASSERT_EQ(runs.plain_report.rounds.size(), 2u);
  // Four scans per image (two scales, each mirrored) against one: the same first model finds
  // more windows to mine, and the models then differ.
  EXPECT_GT(runs.changed_report.rounds[0].mined, runs.plain_report.rounds[0].mined);
  EXPECT_NE(runs.changed, runs.plain);

  for (const std::vector<double>& bad : {std::vector<double>{}, {0.5}, {1.0, 5.0}}) {
    TrainerConfig c = config(1, false);
    c.negative_upscales = bad;
    DetectorModelData model;
    TrainReport report;
    std::string err;
    EXPECT_FALSE(train_detector(c, &model, &report, &err));
    EXPECT_NE(err.find("negative upscales"), std::string::npos) << err;
  }
}

}  // namespace
}  // namespace ubd::train
