// Ignore regions with the toolbox's bbGt semantics, and LAMR with and without them, on
// hand-made cases whose numbers are worked out in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "models/eval/evaluation.h"
#include "models/eval/ignore_regions.h"
#include "models/eval/matching.h"
#include "tests/support/temp_path.h"

namespace ubd::eval {
namespace {

// One 20x20 ignore region at x 100..120; no annotated person near it.
const std::vector<Box> kRegion = {Box{100, 0, 20, 20}};

TEST(IgnoreRegions, CoverageIsByTheDetectionsOwnArea) {
  // 20x20 detection with its right half (10 x 20) inside: 200 / 400.
  EXPECT_DOUBLE_EQ(coverage_by(Box{90, 0, 20, 20}, kRegion[0]), 0.5);
  // A 10x10 detection wholly inside a much larger region is covered fully (IoU would be 0.25).
  EXPECT_DOUBLE_EQ(coverage_by(Box{105, 5, 10, 10}, kRegion[0]), 1.0);
  EXPECT_DOUBLE_EQ(coverage_by(Box{0, 0, 20, 20}, kRegion[0]), 0.0);
  EXPECT_DOUBLE_EQ(coverage_by(Box{100, 0, 0, 20}, kRegion[0]), 0.0);  // empty detection
}

TEST(IgnoreRegions, HalfInsideIsDroppedJustUnderHalfStaysAFalsePositive) {
  const std::vector<Box> truth = {Box{0, 0, 20, 20}};
  const std::vector<Detection> dets = {
      Detection{Box{90, 0, 20, 20}, 0.9f},     // coverage 0.5: dropped
      Detection{Box{89.8f, 0, 20, 20}, 0.8f},  // coverage 9.8 * 20 / 400 = 0.49: a false positive
  };
  auto m = match_detections(dets, truth);
  mark_ignored(dets, kRegion, &m);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_FLOAT_EQ(m[0].score, 0.9f);
  EXPECT_FALSE(m[0].true_positive);
  EXPECT_TRUE(m[0].ignored);
  EXPECT_FLOAT_EQ(m[1].score, 0.8f);
  EXPECT_FALSE(m[1].true_positive);
  EXPECT_FALSE(m[1].ignored);
  // On the curve: only the 0.49 one counts, as one false positive in one image.
  const MissRateCurve c = miss_rate_curve(m, 1, 1);
  ASSERT_EQ(c.fppi.size(), 1u);
  EXPECT_DOUBLE_EQ(c.fppi[0], 1.0);
  EXPECT_DOUBLE_EQ(c.miss_rate[0], 1.0);
}

TEST(IgnoreRegions, MatchedDetectionInsideARegionIsStillAHit) {
  // The person's square lies wholly inside an ignore region (a group behind it, say).
  const std::vector<Box> truth = {Box{100, 0, 20, 20}};
  const std::vector<Detection> dets = {Detection{Box{101, 0, 20, 20}, 0.9f},   // IoU 19/21: a hit
                                       Detection{Box{100, 1, 20, 18}, 0.5f}};  // duplicate: dropped
  auto m = match_detections(dets, truth);
  mark_ignored(dets, {Box{90, -10, 40, 40}}, &m);
  EXPECT_TRUE(m[0].true_positive);
  EXPECT_FALSE(m[0].ignored);
  EXPECT_EQ(m[0].truth, 0);
  EXPECT_FALSE(m[1].true_positive);
  EXPECT_TRUE(m[1].ignored);
  const MissRateCurve c = miss_rate_curve(m, 1, 1);
  ASSERT_EQ(c.fppi.size(), 1u);  // the hit only
  EXPECT_DOUBLE_EQ(c.miss_rate[0], 0.0);
}

// 4 images, 3 people (A in image 0, B in image 1, C in image 3, never found):
//   0.9 hits A (A lies inside an ignore region: still a hit)
//   0.8 false positive in image 0, inside that region        -> dropped with ignore regions
//   0.7 false positive in image 1, outside any region
//   0.6 hits B
//   0.5 false positive in image 2, inside a region there     -> dropped with ignore regions
// Without regions, (fppi, miss) after each: (0,2/3) (.25,2/3) (.5,2/3) (.5,1/3) (.75,1/3);
//   references .01 .. .1778 (6) -> 2/3, .3162 -> 2/3, .5623 and 1 -> 1/3:
//   LAMR = exp((7 ln 2/3 + 2 ln 1/3) / 9) = 0.571496.
// With regions: (0,2/3) (.25,2/3) (.25,1/3): six references -> 2/3, three -> 1/3:
//   LAMR = exp((6 ln 2/3 + 3 ln 1/3) / 9) = 0.529134.
TEST(IgnoreRegions, LamrWithAndWithoutOnAConstructedSet) {
  const Box a{10, 10, 20, 20}, b{50, 10, 20, 20}, c{10, 50, 20, 20};
  const std::vector<std::vector<Box>> truth = {{a}, {b}, {}, {c}};
  const std::vector<std::vector<Box>> ignore = {{Box{0, 0, 100, 40}}, {}, {Box{200, 200, 30, 30}}, {}};
  const std::vector<std::vector<Detection>> dets = {{Detection{a, 0.9f}, Detection{Box{60, 0, 20, 20}, 0.8f}},
                                                    {Detection{Box{150, 150, 20, 20}, 0.7f}, Detection{b, 0.6f}},
                                                    {Detection{Box{205, 205, 20, 20}, 0.5f}},
                                                    {}};
  const DetectorScore s = score_detector("constructed", dets, truth, ignore);
  EXPECT_EQ(s.detections, 5);
  EXPECT_EQ(s.ignored, 2);
  EXPECT_NEAR(s.lamr, std::exp((6 * std::log(2.0 / 3) + 3 * std::log(1.0 / 3)) / 9), 1e-12);
  EXPECT_NEAR(s.lamr, 0.529134, 1e-6);
  EXPECT_NEAR(s.lamr_no_ignore, std::exp((7 * std::log(2.0 / 3) + 2 * std::log(1.0 / 3)) / 9), 1e-12);
  EXPECT_NEAR(s.lamr_no_ignore, 0.571496, 1e-6);
  EXPECT_NEAR(s.mr_at_1, 1.0 / 3, 1e-12);
  EXPECT_FLOAT_EQ(s.score_at_1_fppi, 0.6f);  // the last point at or below 1 FPPI
  // Person matches in set order: A by 0.9, B by 0.6, C missed.
  ASSERT_EQ(s.persons.size(), 3u);
  EXPECT_TRUE(s.persons[0].found);
  EXPECT_FLOAT_EQ(s.persons[0].score, 0.9f);
  EXPECT_DOUBLE_EQ(s.persons[0].iou, 1.0);
  EXPECT_EQ(s.persons[1].image, 1);
  EXPECT_FLOAT_EQ(s.persons[1].score, 0.6f);
  EXPECT_FALSE(s.persons[2].found);
  EXPECT_EQ(s.persons[2].image, 3);
}

TEST(IgnoreRegions, ReadsTheCsvAndRefusesBadLines) {
  const std::string path = test::temp_path("ignore.csv");
  std::ofstream(path) << "image,x,y,w,h,kind\n"
                         "a.png,-10.5,40.25,62,62,person\n"
                         "a.png,1,2,3,4,group\n"
                         "b.png,5,6,7,8,person\n";
  IgnoreRegionsByImage r;
  std::string err;
  ASSERT_TRUE(read_ignore_regions(path, &r, &err)) << err;
  ASSERT_EQ(r.size(), 2u);
  ASSERT_EQ(r["a.png"].size(), 2u);
  EXPECT_FLOAT_EQ(r["a.png"][0].x, -10.5f);
  EXPECT_FLOAT_EQ(r["a.png"][0].y, 40.25f);
  EXPECT_FLOAT_EQ(r["b.png"][0].h, 8.f);

  std::ofstream(path) << "image,x,y,w,h,kind\na.png,1,2,0,4,person\n";
  EXPECT_FALSE(read_ignore_regions(path, &r, &err));
  EXPECT_NE(err.find(":2: empty ignore region"), std::string::npos) << err;
  std::ofstream(path) << "image,x,y,w,h,kind\na.png,1,2\n";
  EXPECT_FALSE(read_ignore_regions(path, &r, &err));
  EXPECT_NE(err.find(":2: expected"), std::string::npos) << err;
  EXPECT_FALSE(read_ignore_regions(path + ".absent", &r, &err));
}

}  // namespace
}  // namespace ubd::eval
