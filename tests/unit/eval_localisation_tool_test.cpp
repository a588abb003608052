// Offsets of matched detections against the ground-truth square, their statistics and the
// per-person matches dump, on hand-made numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "models/eval/evaluation.h"
#include "models/eval/localisation.h"
#include "tests/support/temp_path.h"

namespace ubd::eval {
namespace {

TEST(Localisation, OffsetsAreInUnitsOfTheTruthSide) {
  // Truth square side 20 centred at (20, 20); detection side 22 centred at (22, 19).
  const Offsets o = offsets_of(Box{11, 8, 22, 22}, Box{10, 10, 20, 20});
  EXPECT_NEAR(o.dx, 0.1, 1e-12);
  EXPECT_NEAR(o.dy, -0.05, 1e-12);
  EXPECT_NEAR(o.log_side, std::log(1.1), 1e-7);
}

TEST(Localisation, MeanAndSampleSdOverFoundPersons) {
  // dx of the three found: 0.1, -0.1, 0.3 -> mean 0.1, sample sd sqrt((0 + .04 + .04) / 2) = 0.2.
  // The unfound person and, above a threshold, the low-scored match do not count.
  std::vector<PersonMatch> p(4);
  const Box g{0, 0, 10, 10};
  const float dx[] = {1, -1, 3};
  const float score[] = {0.9f, 0.8f, 0.1f};
  for (int i = 0; i < 3; ++i) {
    p[i].truth = g;
    p[i].found = true;
    p[i].box = Box{dx[i], 0, 10, 10};
    p[i].score = score[i];
  }
  p[3].truth = g;
  const OffsetStats all = localisation_stats(p);
  EXPECT_EQ(all.n, 3);
  EXPECT_NEAR(all.mean.dx, 0.1, 1e-7);
  EXPECT_NEAR(all.sd.dx, 0.2, 1e-7);
  EXPECT_NEAR(all.mean.dy, 0.0, 1e-12);
  EXPECT_NEAR(all.sd.log_side, 0.0, 1e-12);
  const OffsetStats top = localisation_stats(p, 0.5f);
  EXPECT_EQ(top.n, 2);
  EXPECT_NEAR(top.mean.dx, 0.0, 1e-7);
  EXPECT_NEAR(top.sd.dx, std::sqrt(0.02), 1e-7);
}

TEST(Localisation, MatchesCsvHasOneLinePerPersonAndView) {
  std::vector<AnnotatedImage> set(1);
  set[0].image_path = "/x/PNGImages/a.png";
  set[0].width = 100, set[0].height = 100;
  set[0].persons = {Box{10, 10, 20, 40}, Box{60, 20, 20, 40}};  // cut at max(30, 40) = 40
  const auto truth = upper_body_truth(set);                     // sides 16.4
  const std::vector<std::vector<Detection>> dets = {{Detection{truth[0][0], 2.5f}}};
  DetectorScore full = score_detector("my, model", dets, truth);
  DetectorScore robot = full;
  robot.view = View::kRobot;
  const std::string path = test::temp_path("matches.csv");
  std::string err;
  ASSERT_TRUE(write_matches_csv(path, {full, robot}, set, &err)) << err;
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0],
            "detector,view,image,object,cut_row,gt_x,gt_y,gt_side,found,det_x,det_y,det_w,det_h,score,iou,at_1fppi,"
            "dx,dy,log_side");
  EXPECT_EQ(lines[1],
            "\"my, model\",full,a.png,1,,11.80,10.00,16.40,1,11.80,10.00,16.40,16.40,2.5,1.0000,1,"
            "0.0000,0.0000,0.0000");
  EXPECT_EQ(lines[2], "\"my, model\",full,a.png,2,,61.80,20.00,16.40,0,,,,,,,0,,,");
  EXPECT_EQ(lines[4].substr(0, 33), "\"my, model\",robot,a.png,2,40,61.8");
}

}  // namespace
}  // namespace ubd::eval
