// Full-body window (--shape fullbody): the geometry of a full-body crop, the mapping of its
// detection boxes to the upper-body square (DESIGN.md section 6), and a tiny real training run
// whose blob the engine accepts with that geometry (same bytes for any thread count).
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include <opencv2/imgcodecs.hpp>

#include "engine/core/upper_body.h"
#include "engine/detect/detector_model.h"
#include "models/eval/annotation.h"
#include "models/format/detector_blob.h"
#include "models/trainer/trainer.h"
#include "models/trainer/training_windows.h"
#include "models/trainer/window_crop.h"
#include "tests/support/box_expect.h"
#include "tests/support/test_data.h"
#include "tests/support/trainer_inputs.h"
#include "tests/support/temp_path.h"

namespace ubd::train {
namespace {

using test::noise_image;

TEST(FullBodyWindow, Geometry) {
  const WindowGeometry g = window_geometry(WindowShape::kFullBody);
  test::expect_window_sizes(g, {100, 41, 128, 64, 32, 16});
  EXPECT_EQ(g.frame_pad_h, 12);
  EXPECT_EQ(g.frame_pad_w, 12);
  EXPECT_FALSE(g.square());
  EXPECT_TRUE(window_geometry(WindowShape::kUpperBody).square());
}

TEST(FullBodyWindow, InriaCropsPaddedWindowIsTheInriaWindow) {
  const WindowGeometry g = window_geometry(WindowShape::kFullBody);
  // 96x160 INRIA crop: person 96 px tall from row 32, centred at x = 48; the 64x128 INRIA
  // window is x 16..80, y 16..144.
  const Box ob = object_box(WindowShape::kFullBody, g, 96, 160);
  EXPECT_FLOAT_EQ(ob.h, 100.f);
  EXPECT_FLOAT_EQ(ob.w, 41.f);
  EXPECT_FLOAT_EQ(ob.y, 30.f);  // head top (row 32) 2 px below the box top
  EXPECT_FLOAT_EQ(ob.x + ob.w / 2, 48.f);
  const Box pw = padded_window(ob, g);
  EXPECT_FLOAT_EQ(pw.x, 16.f);
  EXPECT_FLOAT_EQ(pw.y, 16.f);
  EXPECT_FLOAT_EQ(pw.w, 64.f);
  EXPECT_FLOAT_EQ(pw.h, 128.f);
  // 64x128 MIT crop: the crop is the padded window.
  const Box pm = padded_window(object_box(WindowShape::kFullBody, g, 64, 128), g);
  EXPECT_FLOAT_EQ(pm.x, 0.f);
  EXPECT_FLOAT_EQ(pm.y, 0.f);
  EXPECT_FLOAT_EQ(pm.h, 128.f);

  // Cut pixel for pixel: the 80x144 feature crop is the image's pixels 8..88 x 8..152.
  const cv::Mat img = noise_image(96, 160, 3);
  const cv::Mat crop = cut_window(img, ob, g);
  ASSERT_EQ(crop.cols, 80);
  ASSERT_EQ(crop.rows, 144);
  EXPECT_EQ(cv::norm(crop, img(cv::Rect(8, 8, 80, 144)), cv::NORM_INF), 0.0);
}

TEST(FullBodyWindow, DetectionMapsToTheUpperBodySquare) {
  const WindowGeometry g = window_geometry(WindowShape::kFullBody);
  // By construction the positive's object box maps onto the crop's upper-body square.
  for (int size : {0, 1}) {
    const int w = size ? 64 : 96, h = size ? 128 : 160;
    const Box ub = full_body_to_upper_body(object_box(WindowShape::kFullBody, g, w, h));
    const Box truth = inria_upper_body(w, h);
    ubd::test::expect_box_near(ub, truth, 1e-4);
  }
  // A detection of height 250: side 0.41 * 0.96 * 250, top 5 px below, same centre.
  const Box ub = full_body_to_upper_body(Box{100.f, 50.f, 102.5f, 250.f});
  EXPECT_NEAR(ub.w, kUpperBodySidePerHeight * 0.96 * 250, 1e-3);
  EXPECT_NEAR(ub.h, ub.w, 1e-6);
  EXPECT_NEAR(ub.y, 55.0, 1e-4);
  EXPECT_NEAR(ub.x + ub.w / 2, 151.25, 1e-4);
}

TEST(FullBodyWindow, RandomNegativesHaveTheModelAspect) {
  const WindowGeometry g = window_geometry(WindowShape::kFullBody);
  const std::string dir = test::temp_path("fullbody_neg");
  std::filesystem::create_directories(dir);
  cv::imwrite(dir + "/a.png", noise_image(300, 200, 1));
  std::vector<WindowJob> jobs;
  std::string err;
  ASSERT_TRUE(random_negative_jobs({dir + "/a.png"}, 0, 50, 1, g, &jobs, &err)) << err;
  ASSERT_EQ(jobs.size(), 50u);
  for (const WindowJob& j : jobs) {
    EXPECT_NEAR(j.object.w / j.object.h, 0.41, 1e-5);
    EXPECT_GE(j.object.h, 100.f - 1e-3f);
    const Box pw = padded_window(j.object, g);
    EXPECT_GE(pw.x, -1e-3f);
    EXPECT_GE(pw.y, -1e-3f);
    EXPECT_LE(pw.x + pw.w, 300.f + 1e-3f);
    EXPECT_LE(pw.y + pw.h, 200.f + 1e-3f);
  }
}

TEST(FullBodyTraining, TinyRunGivesAFullBodyBlob) {
  const std::string pos = ubd::test::shared_path("data/inria_pos");
  const std::string neg = ubd::test::shared_path("data/negatives");
  if (pos.empty() || neg.empty()) GTEST_SKIP() << "../shared/data not present";
  auto train = [&](int threads) {
    TrainerConfig c;
    c.positives_dir = pos;
    c.negatives_dir = neg;
    variant_channels('b', &c.channels);
    c.shape = WindowShape::kFullBody;
    c.geometry = window_geometry(c.shape);
    c.max_positive_images = 24;
    c.max_negative_images = 10;
    c.rounds = {4, 16};
    c.initial_negatives = 300;
    c.negatives_per_image = 10;
    c.threads = threads;
    DetectorModelData model;
    TrainReport report;
    std::string err;
    EXPECT_TRUE(train_detector(c, &model, &report, &err)) << err;
    EXPECT_EQ(report.features, 10 * 32 * 16);
    EXPECT_EQ(report.part_negatives, 24 * 4);
    return build_detector_blob(model, &err);
  };
  const auto a = train(2), b = train(1);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  DetectorModel m;
  ASSERT_EQ(m.open(a.data(), a.size()), Status::kOk) << m.error();
  EXPECT_EQ(m.params().model_h, 100);
  EXPECT_EQ(m.params().model_w, 41);
  EXPECT_EQ(m.params().padded_h, 128);
  EXPECT_EQ(m.params().padded_w, 64);
  EXPECT_EQ(m.params().pad_h, 12);
  EXPECT_EQ(m.params().pad_w, 12);
  EXPECT_EQ(m.params().per_octave, 8);
  EXPECT_EQ(m.params().approx, 7);
}

}  // namespace
}  // namespace ubd::train
