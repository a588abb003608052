// Training-window geometry: positives cut pixel for pixel, the person-part squares (nested,
// shifted, lower), and the bootstrapping margin's range check.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "models/eval/matching.h"
#include "models/trainer/hard_negative_mining.h"
#include "models/trainer/trainer.h"
#include "models/trainer/training_windows.h"
#include "models/trainer/window_crop.h"
#include "tests/support/box_expect.h"
#include "tests/support/trainer_inputs.h"

namespace ubd::train {
namespace {

using test::noise_image;

TEST(TrainingWindows, PositiveCutPixelForPixel) {
  // The INRIA upper body (39.4 px, at a fractional row) is within 3% of the 40 px object: the
  // crop must be the image's own pixels around it (no interpolation blur), at the rounded
  // position.
  const WindowGeometry g;
  const cv::Mat img = noise_image(96, 160, 3);
  const Box ub = inria_upper_body(96, 160);
  const cv::Mat crop = cut_window(img, ub, g);
  ASSERT_EQ(crop.cols, g.crop_w());
  ASSERT_EQ(crop.rows, g.crop_h());
  const int x0 = static_cast<int>(std::lround(ub.x + ub.w / 2 - g.crop_w() / 2.0));
  const int y0 = static_cast<int>(std::lround(ub.y + ub.h / 2 - g.crop_h() / 2.0));
  const cv::Mat expected = img(cv::Rect(x0, y0, g.crop_w(), g.crop_h()));
  EXPECT_EQ(cv::norm(crop, expected, cv::NORM_INF), 0.0);
  // Mirrored: the same pixels flipped.
  cv::Mat flipped;
  cv::flip(expected, flipped, 1);
  EXPECT_EQ(cv::norm(cut_window(img, ub, g, 0.0, true), flipped, cv::NORM_INF), 0.0);
  // A 64x128 MIT-style crop (upper body at rows 16..55.4): the 80 px crop overhangs by 8 px
  // left and right and 4 px at the top, filled by replication.
  const cv::Mat narrow = noise_image(64, 128, 4);
  const cv::Mat c2 = cut_window(narrow, inria_upper_body(64, 128), g);
  EXPECT_EQ(cv::norm(c2(cv::Rect(8, 4, 64, 76)), narrow(cv::Rect(0, 0, 64, 76)), cv::NORM_INF), 0.0);
  EXPECT_EQ(c2.at<cv::Vec3b>(10, 0), narrow.at<cv::Vec3b>(6, 0));
  EXPECT_EQ(c2.at<cv::Vec3b>(0, 79), narrow.at<cv::Vec3b>(0, 63));
  // Rotated, the crop is resampled: no longer the image's pixels.
  EXPECT_GT(cv::norm(cut_window(img, ub, g, 3.0), expected, cv::NORM_INF), 0.0);
}

TEST(TrainingWindows, WindowWhollyOutsideTheImageIsEmpty) {
  // Native scale (pixel for pixel) and a large box (area resampling), both far off the image:
  // an empty crop the feature jobs report as an error, instead of an OpenCV exception.
  const WindowGeometry g;
  const cv::Mat img = noise_image(96, 160, 5);
  EXPECT_TRUE(cut_window(img, Box{500.0f, 20.0f, 40.0f, 40.0f}, g).empty());
  EXPECT_TRUE(cut_window(img, Box{-900.0f, -900.0f, 200.0f, 200.0f}, g).empty());
  // Partly outside is still cut (replicated borders).
  EXPECT_EQ(cut_window(img, Box{80.0f, 20.0f, 40.0f, 40.0f}, g).cols, g.crop_w());
}

TEST(TrainingWindows, NestedPartSquaresAreWrongButInside) {
  const Box ub = inria_upper_body(96, 160);
  const std::vector<Box> parts = nested_part_squares(ub);
  ASSERT_EQ(parts.size(), 6u);
  const WindowGeometry g;
  int smaller = 0;
  for (const Box& p : parts) {
    const double iou = eval::intersection_over_union(p, ub);
    EXPECT_LT(iou, kPartMaxIou) << p.x << "," << p.y << " " << p.w;  // mined as a mistake too
    EXPECT_GT(iou, 0.2);                                             // but close to the truth
    EXPECT_EQ(p.w, p.h);
    if (p.w < ub.w) {
      ++smaller;
      // Nested: inside the upper body.
      EXPECT_GE(p.x, ub.x - 1e-4f);
      EXPECT_GE(p.y, ub.y - 1e-4f);
      EXPECT_LE(p.x + p.w, ub.x + ub.w + 1e-4f);
      EXPECT_LE(p.y + p.h, ub.y + ub.h + 1e-4f);
    } else {
      // Shifted: the padded window's cells stay on the 96 px crop (no zero-padded columns).
      const double pad = (g.padded_w - g.object_w) / 2.0 * p.w / g.object_w;
      EXPECT_GT(p.x - pad + g.shrink * p.w / g.object_w / 2, 0.0);
      EXPECT_LT(p.x + p.w + pad - g.shrink * p.w / g.object_w / 2, 96.0);
    }
  }
  EXPECT_EQ(smaller, 4);
}

TEST(TrainingWindows, LowerPartSquaresAreSmallerLowerAndWrong) {
  const Box ub = inria_upper_body(96, 160);
  const std::vector<Box> parts = lower_part_squares(ub);
  ASSERT_EQ(parts.size(), 6u);
  for (const Box& p : parts) {
    const double iou = eval::intersection_over_union(p, ub);
    EXPECT_LT(iou, kPartMaxIou) << p.y << " " << p.w;
    EXPECT_GT(iou, 0.15);
    EXPECT_EQ(p.w, p.h);
    EXPECT_LT(p.w, 0.85f * ub.w);
    EXPECT_GE(p.y - ub.y, 0.3f * ub.w - 1e-4f);  // on the chest and belly, not the head
    EXPECT_NEAR(p.x + p.w / 2, ub.x + ub.w / 2, 1e-4);
    EXPECT_LE(p.y + p.h, 160.f);
  }
}

TEST(TrainingWindows, LowerPartsAddSixPartNegativesPerPerson) {
  const WindowGeometry g = window_geometry(WindowShape::kHalfBody);
  const Box p = inria_person(96, 160), ub = inria_upper_body(96, 160);
  const Box object = object_box(WindowShape::kHalfBody, g, 96, 160);
  PartOptions parts;
  const std::size_t without = person_part_boxes(WindowShape::kHalfBody, g, parts, p, ub, object).size();
  parts.lower = true;
  const std::vector<Box> with = person_part_boxes(WindowShape::kHalfBody, g, parts, p, ub, object);
  ASSERT_EQ(with.size(), without + 6);
  const std::vector<Box> squares = lower_part_squares(ub);
  for (std::size_t i = 0; i < 6; ++i)
    ubd::test::expect_box_near(with[without + i], upper_body_to_half_body(squares[i], g), 1e-4);
}

TEST(TrainingWindows, MiningMarginMustBeANonNegativeNumber) {
  TrainerConfig c;
  c.positives_dir = c.negatives_dir = "/nonexistent";
  variant_channels('b', &c.channels);
  DetectorModelData model;
  TrainReport report;
  std::string err;
  for (float bad : {-0.5f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    c.mining_margin = bad;
    EXPECT_FALSE(train_detector(c, &model, &report, &err));
    EXPECT_NE(err.find("mining margin"), std::string::npos) << err;
  }
}

}  // namespace
}  // namespace ubd::train
