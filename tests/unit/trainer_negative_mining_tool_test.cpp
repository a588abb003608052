// Mining the person-free images also upscaled and mirrored (TrainerConfig::negative_upscales,
// mirror_negative_images) on a tiny real run (shared/data; skipped without it): it finds more
// false positives than mining the originals alone, stays byte-identical for any thread count,
// and bad factors are refused with a message.
#include <gtest/gtest.h>

#include "engine/detect/detector_model.h"
#include "models/format/detector_blob.h"
#include "models/trainer/trainer.h"
#include "tests/support/test_data.h"

namespace ubd::train {
namespace {

TrainerConfig tiny(const std::string& pos, const std::string& neg, int threads) {
  TrainerConfig c;
  c.positives_dir = pos;
  c.negatives_dir = neg;
  variant_channels('b', &c.channels);
  c.max_positive_images = 24;  // x 6 augmentations = 144 positives
  c.max_negative_images = 10;
  c.rounds = {4, 16};  // one bootstrapping round
  c.initial_negatives = 300;
  c.negatives_per_image = 200;  // large, so that the count mined says how many the scans found
  c.parts_per_crop = 0;
  c.threads = threads;
  c.seed = 3;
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

TEST(TrainerNegativeMining, UpscaledAndMirroredScansFindMoreAndStayDeterministic) {
  const std::string pos = ubd::test::shared_path("data/inria_pos");
  const std::string neg = ubd::test::shared_path("data/negatives");
  if (pos.empty() || neg.empty()) GTEST_SKIP() << "../shared/data not present";
  TrainReport plain_report;
  const auto plain = train_blob(tiny(pos, neg, 2), &plain_report);

  auto augmented = [&](int threads) {
    TrainerConfig c = tiny(pos, neg, threads);
    c.negative_upscales = {1.0, 2.0};
    c.mirror_negative_images = true;
    return c;
  };
  TrainReport r2, r1;
  const auto a = train_blob(augmented(2), &r2);
  const auto b = train_blob(augmented(1), &r1);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b) << "same seed, different thread count: blobs differ";
  ASSERT_EQ(r2.rounds.size(), 2u);
  ASSERT_EQ(plain_report.rounds.size(), 2u);
  // Four scans per image (two scales, each mirrored) against one: the same first model finds
  // more windows to mine, and the models then differ.
  EXPECT_GT(r2.rounds[0].mined, plain_report.rounds[0].mined);
  EXPECT_NE(a, plain);

  DetectorModel m;
  ASSERT_EQ(m.open(a.data(), a.size()), Status::kOk) << m.error();
  EXPECT_EQ(m.tree_count(), 16);
}

TEST(TrainerNegativeMining, RefusesBadUpscales) {
  const std::string pos = ubd::test::shared_path("data/inria_pos");
  const std::string neg = ubd::test::shared_path("data/negatives");
  if (pos.empty() || neg.empty()) GTEST_SKIP() << "../shared/data not present";
  for (const std::vector<double>& bad : {std::vector<double>{}, {0.5}, {1.0, 5.0}}) {
    TrainerConfig c = tiny(pos, neg, 1);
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
