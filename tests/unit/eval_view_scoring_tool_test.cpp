// Scoring one detector in both views: the box mapping is fitted on the full view and kept for
// the robot view, each view is run once, ignore regions follow the view.
#include <gtest/gtest.h>

#include "models/eval/view_scoring.h"

namespace ubd::eval {
namespace {

// Two images, one person each (height 100 from row 10: cut at 60).
std::vector<AnnotatedImage> two_images() {
  std::vector<AnnotatedImage> set(2);
  for (int i = 0; i < 2; ++i) {
    set[i].image_path = "/x/img" + std::to_string(i) + ".png";
    set[i].width = 200, set[i].height = 150;
    set[i].persons = {Box{20.f + 50 * i, 10, 40, 100}};
  }
  return set;
}

TEST(ViewScoring, MappingFittedOnTheFullViewIsKeptForTheRobotView) {
  const auto set = two_images();
  const auto truth = upper_body_truth(set);
  int runs_full = 0, runs_robot = 0;
  // A full-body detector: the whole person in the full view; in the robot view it only sees the
  // person down to the cut and returns that box (height 50 instead of 100).
  DetectorSource src{"peer",
                     BoxKind::kPedestrian,
                     {View::kFull, View::kRobot},
                     [&](View v, PerImage* out, double* ms, std::string*) {
                       (v == View::kFull ? runs_full : runs_robot) += 1;
                       out->assign(set.size(), {});
                       for (std::size_t i = 0; i < set.size(); ++i) {
                         Box b = set[i].persons[0];
                         if (v == View::kRobot) b.h = robot_cut_row(set[i].persons) - b.y;
                         (*out)[i].push_back(Detection{b, 1.f});
                       }
                       *ms = v == View::kFull ? 2.0 : 1.0;
                       return true;
                     }};
  std::vector<DetectorScore> scores;
  std::string err;
  const std::vector<std::vector<std::vector<Box>>> no_ignore(2, std::vector<std::vector<Box>>(2));
  ASSERT_TRUE(score_in_views(src, {View::kFull, View::kRobot}, truth, no_ignore, &scores, &err)) << err;
  EXPECT_EQ(runs_full, 1);  // the fit's run is the full view's run
  EXPECT_EQ(runs_robot, 1);
  ASSERT_EQ(scores.size(), 2u);
  EXPECT_EQ(scores[0].view, View::kFull);
  EXPECT_NEAR(scores[0].lamr, 1e-10, 1e-12);  // both found, nothing else
  EXPECT_DOUBLE_EQ(scores[0].ms_per_image, 2.0);
  // The robot boxes, mapped as full-body boxes (side 0.41 * 50 = 20.5 vs 41), have IoU 0.25: missed.
  EXPECT_EQ(scores[1].view, View::kRobot);
  EXPECT_DOUBLE_EQ(scores[1].lamr, 1.0);
  EXPECT_EQ(scores[1].mapping, scores[0].mapping);
  EXPECT_NE(scores[1].mapping.find("fitted on the full view, 2 votes"), std::string::npos) << scores[1].mapping;
}

TEST(ViewScoring, SquaresAreNotMappedAndMissingViewsAreSkipped) {
  const auto set = two_images();
  const auto truth = upper_body_truth(set);
  DetectorSource src{"list", BoxKind::kSquare, {View::kRobot}, [&](View, PerImage* out, double* ms, std::string*) {
                       out->assign(set.size(), {});
                       (*out)[0].push_back(Detection{truth[0][0], 1.f});
                       *ms = 0;
                       return true;
                     }};
  std::vector<DetectorScore> scores;
  std::string err;
  const std::vector<std::vector<std::vector<Box>>> no_ignore(2, std::vector<std::vector<Box>>(2));
  ASSERT_TRUE(score_in_views(src, {View::kFull, View::kRobot}, truth, no_ignore, &scores, &err)) << err;
  ASSERT_EQ(scores.size(), 1u);
  EXPECT_EQ(scores[0].view, View::kRobot);
  EXPECT_EQ(scores[0].mapping, "");
  EXPECT_DOUBLE_EQ(scores[0].lamr, 0.5);
}

TEST(ViewScoring, IgnoreRegionsInTheRobotViewAreCutAtTheImagesCut) {
  const auto set = two_images();  // cut at 60 in both
  IgnoreRegionsByImage regions;
  regions["img0.png"] = {Box{100, 40, 30, 30}, Box{100, 80, 10, 10}};
  const auto full = ignore_regions_in_view(regions, set, View::kFull);
  const auto robot = ignore_regions_in_view(regions, set, View::kRobot);
  ASSERT_EQ(full[0].size(), 2u);
  EXPECT_TRUE(full[1].empty());
  ASSERT_EQ(robot[0].size(), 1u);
  EXPECT_FLOAT_EQ(robot[0][0].h, 20.f);
}

}  // namespace
}  // namespace ubd::eval
