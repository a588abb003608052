// PASCAL matching, MR-FPPI curve, LAMR and the fitted peer box mapping on hand-made cases.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/upper_body.h"
#include "models/eval/box_mapping.h"
#include "models/eval/evaluation.h"
#include "models/eval/matching.h"
#include "models/eval/miss_rate.h"

namespace ubd::eval {
namespace {

TEST(Matching, IntersectionOverUnion) {
  // Two 10x10 squares shifted by 5 px: intersection 50, union 150.
  EXPECT_NEAR(intersection_over_union(Box{0, 0, 10, 10}, Box{5, 0, 10, 10}), 1.0 / 3.0, 1e-12);
  EXPECT_EQ(intersection_over_union(Box{0, 0, 10, 10}, Box{10, 0, 10, 10}), 0.0);
  EXPECT_EQ(intersection_over_union(Box{0, 0, 10, 10}, Box{0, 0, 10, 10}), 1.0);
}

TEST(Matching, GreedyByScoreEachTruthOnce) {
  const std::vector<Box> truth = {Box{0, 0, 10, 10}, Box{100, 0, 10, 10}};
  const std::vector<Detection> dets = {
      Detection{Box{1, 0, 10, 10}, 0.5f},   // IoU 9/11 with truth 0, but scored lower
      Detection{Box{0, 0, 10, 10}, 0.9f},   // takes truth 0 first
      Detection{Box{100, 0, 10, 5}, 0.7f},  // IoU exactly 0.5 with truth 1: not a match (> 0.5 needed)
      Detection{Box{50, 0, 10, 10}, 0.8f},  // overlaps nothing
  };
  const auto m = match_detections(dets, truth);
  ASSERT_EQ(m.size(), 4u);
  EXPECT_FLOAT_EQ(m[0].score, 0.9f);
  EXPECT_TRUE(m[0].true_positive);
  EXPECT_FALSE(m[1].true_positive);  // 0.8
  EXPECT_FALSE(m[2].true_positive);  // 0.7, IoU 0.5
  EXPECT_FALSE(m[3].true_positive);  // 0.5: truth 0 already taken
}

// Hand case: 8 images, 4 people; pooled detections in score order
//   k:    1  2  3  4  5  6  7  8  9  10 11 12 13
//   tp:   T  F  T  F  F  T  F  F  F  F  F  F  T
// After each: fppi = FP/8, miss = 1 - TP/4:
//   (0,.75) (.125,.75) (.125,.5) (.25,.5) (.375,.5) (.375,.25) (.5,.25) ... (1.0,.25 at k=11)
//   (1.125,.25) (1.125,0)
// Reference points and the last curve point at or below each:
//   .01 .0178 .0316 .0562 .1 -> k=1: .75 (five times)
//   .1778 -> k=3: .5      .3162 -> k=4: .5      .5623 -> k=7: .25      1.0 -> k=11: .25
// LAMR = exp((5 ln .75 + 2 ln .5 + 2 ln .25) / 9) = exp(-0.621920) = 0.536912.
std::vector<MatchedDetection> hand_case() {
  const char* pattern = "TFTFFTFFFFFFT";
  std::vector<MatchedDetection> d;
  for (int k = 0; pattern[k]; ++k) d.push_back(MatchedDetection{1.0f - 0.01f * k, pattern[k] == 'T'});
  return d;
}

TEST(MissRate, HandCaseLamr) {
  auto pooled = hand_case();
  std::reverse(pooled.begin(), pooled.end());  // order must come from the scores, not the input
  const MissRateCurve c = miss_rate_curve(pooled, 4, 8);
  ASSERT_EQ(c.fppi.size(), 13u);
  EXPECT_DOUBLE_EQ(c.fppi[2], 0.125);
  EXPECT_DOUBLE_EQ(c.miss_rate[2], 0.5);
  EXPECT_DOUBLE_EQ(miss_rate_at(c, 0.1), 0.75);
  EXPECT_DOUBLE_EQ(miss_rate_at(c, 1.0), 0.25);
  const double expected = std::exp((5 * std::log(0.75) + 2 * std::log(0.5) + 2 * std::log(0.25)) / 9);
  EXPECT_NEAR(log_average_miss_rate(c), expected, 1e-12);
  EXPECT_NEAR(log_average_miss_rate(c), 0.536912, 1e-6);
}

TEST(MissRate, ExtremeDetectors) {
  // Nothing detected: miss 1 everywhere.
  EXPECT_DOUBLE_EQ(log_average_miss_rate(miss_rate_curve({}, 5, 10)), 1.0);
  // Everything found before any false positive: miss 0, clipped to 1e-10 in the log.
  const MissRateCurve perfect = miss_rate_curve({{0.9f, true}, {0.8f, true}, {0.1f, false}}, 2, 10);
  EXPECT_NEAR(log_average_miss_rate(perfect), 1e-10, 1e-15);
  // Nine reference points, 10^-2 .. 10^0 in quarter decades.
  const auto r = lamr_reference_points();
  ASSERT_EQ(r.size(), 9u);
  EXPECT_NEAR(r.front(), 0.01, 1e-15);
  EXPECT_NEAR(r[4], 0.1, 1e-15);
  EXPECT_NEAR(r.back(), 1.0, 1e-15);
}

TEST(ScoreDetector, EndToEndOnTwoImages) {
  // Image 0: one person, found (0.9) plus a false positive (0.3). Image 1: one person, missed,
  // one false positive (0.5). Curve: (0, .5) (.5, .5) (1, .5): MR 0.5 at every reference.
  const std::vector<std::vector<Box>> truth = {{Box{0, 0, 10, 10}}, {Box{0, 0, 10, 10}}};
  const std::vector<std::vector<Detection>> dets = {
      {Detection{Box{0, 0, 10, 10}, 0.9f}, Detection{Box{40, 40, 10, 10}, 0.3f}},
      {Detection{Box{40, 40, 10, 10}, 0.5f}}};
  const DetectorScore s = score_detector("x", dets, truth);
  EXPECT_NEAR(s.lamr, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(s.mr_at_1, 0.5);
  EXPECT_EQ(s.detections, 3);
}

TEST(DetectorScore, TheMatchingThresholdDecidesWhatANearMissIs) {
  // A square shifted by a third of its side: IoU (2/3) / (4/3) = 0.5 exactly, not above it.
  const std::vector<std::vector<Box>> truth = {{Box{0, 0, 30, 30}}};
  const std::vector<std::vector<Detection>> dets = {{Detection{Box{10, 0, 30, 30}, 1.0f}}};
  const DetectorScore pascal = score_detector("x", dets, truth);
  EXPECT_FALSE(pascal.persons[0].found);
  EXPECT_DOUBLE_EQ(pascal.mr_at_1, 1.0);
  const DetectorScore loose = score_detector("x", dets, truth, {}, 0.3);
  EXPECT_TRUE(loose.persons[0].found);
  EXPECT_NEAR(loose.persons[0].iou, 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(loose.mr_at_1, 0.0);
}

TEST(BoxMapping, FitRecoversAKnownMapping) {
  // A full-body "peer" whose boxes are the person box scaled by 1.1 about its centre and
  // shifted down 2% of the height: the fitted mapping must map them back onto the squares.
  std::vector<std::vector<Detection>> dets(3);
  std::vector<std::vector<Box>> truth(3);
  for (int i = 0; i < 3; ++i) {
    const Box person{10.f + 50 * i, 20.f, 40.f + 10 * i, 100.f + 20 * i};
    truth[i].push_back(person_upper_body(person));
    const float w = person.w * 1.1f, h = person.h * 1.1f;
    dets[i].push_back(
        Detection{Box{person.x + person.w / 2 - w / 2, person.y - 0.05f * person.h + 0.02f * h, w, h}, 1.f});
  }
  int votes = 0;
  const BoxMapping m = fit_box_mapping(dets, truth, full_body_mapping(), &votes);
  EXPECT_EQ(votes, 3);
  for (int i = 0; i < 3; ++i) {
    const Box b = apply_mapping(m, dets[i][0].box);
    EXPECT_NEAR(intersection_over_union(b, truth[i][0]), 1.0, 1e-4);
  }
  EXPECT_NEAR(m.side_per_h, 0.41 / 1.1, 1e-4);
}

}  // namespace
}  // namespace ubd::eval
