// The robot view: where each image is cut, what the detectors are given, how ignore regions
// and peer caches follow the view.
#include <gtest/gtest.h>

#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "engine/core/upper_body.h"
#include "models/eval/annotation.h"
#include "models/eval/peer_runner.h"
#include "models/eval/robot_view.h"
#include "models/eval/ubd_blob_source.h"
#include "tests/support/test_data.h"
#include "tests/support/temp_path.h"

namespace ubd::eval {
namespace {

TEST(RobotView, CutRowOfAHandWrittenAnnotation) {
  const std::string path = test::temp_path("robot_cut.txt");
  std::ofstream(path)
      << "Image size (X x Y x C) : 120 x 100 x 3\n"
         "Bounding box for object 1 \"PASpersonWalking\" (Xmin, Ymin) - (Xmax, Ymax) : (11, 21) - (40, 100)\n"
         "Bounding box for object 2 \"PASpersonWalking\" (Xmin, Ymin) - (Xmax, Ymax) : (51, 41) - (70, 81)\n";
  AnnotatedImage img;
  std::string err;
  ASSERT_TRUE(read_pascal_annotation(path, ::testing::TempDir(), &img, &err)) << err;
  // Object 1: top 20, h 80 -> waist at 60. Object 2: top 40, h 41 -> 60.5, the lowest: cut 61.
  // (Reading y0 as the top would give 62, h = y1 - y0 would give 60.)
  EXPECT_EQ(robot_cut_row(img.persons), 61);
  // Every upper-body square ends above the cut: object 2's at 40 + 0.41 * 41 = 56.81.
  for (const auto& p : img.persons) EXPECT_LT(person_upper_body(p).y + person_upper_body(p).h, 61.f);
}

TEST(RobotView, VisibleRowsAndTheCutImage) {
  EXPECT_EQ(robot_cut_row({}), 0);
  EXPECT_EQ(visible_rows(View::kRobot, 61, 100), 61);
  EXPECT_EQ(visible_rows(View::kRobot, 0, 100), 100);    // nobody annotated: left whole
  EXPECT_EQ(visible_rows(View::kRobot, 130, 100), 100);  // a size line that lies
  EXPECT_EQ(visible_rows(View::kFull, 61, 100), 100);
  cv::Mat bgr(100, 120, CV_8UC3, cv::Scalar(1, 2, 3));
  const cv::Mat cut = view_image(bgr, View::kRobot, 61);
  EXPECT_EQ(cut.rows, 61);
  EXPECT_EQ(cut.cols, 120);
  EXPECT_EQ(cut.data, bgr.data);  // the top rows themselves, not a copy
  EXPECT_TRUE(cut.isContinuous());
}

TEST(RobotView, IgnoreRegionsAreCutAtTheBottomOnly) {
  const std::vector<Box> regions = {Box{-10, 50, 20, 20}, Box{30, 70, 10, 10}, Box{40, 0, 10, 10}};
  const auto clipped = clip_to_rows(regions, 61);
  ASSERT_EQ(clipped.size(), 2u);  // the one starting at row 70 is out of view
  EXPECT_FLOAT_EQ(clipped[0].x, -10.f);
  EXPECT_FLOAT_EQ(clipped[0].w, 20.f);
  EXPECT_FLOAT_EQ(clipped[0].y, 50.f);
  EXPECT_FLOAT_EQ(clipped[0].h, 11.f);
  EXPECT_FLOAT_EQ(clipped[1].h, 10.f);
}

TEST(RobotView, ParsesViewLists) {
  std::vector<View> v;
  std::string err;
  ASSERT_TRUE(parse_views("robot,full", &v, &err)) << err;
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0], View::kRobot);
  EXPECT_STREQ(view_name(v[1]), "full");
  EXPECT_FALSE(parse_views("full,full", &v, &err));
  EXPECT_FALSE(parse_views("side", &v, &err));
  EXPECT_NE(err.find("unknown view 'side'"), std::string::npos);
  EXPECT_FALSE(parse_views("", &v, &err));
  EXPECT_FALSE(parse_views("full,", &v, &err));
  EXPECT_FALSE(parse_views("full,,robot", &v, &err));
  EXPECT_NE(err.find("empty item"), std::string::npos) << err;
}

TEST(RobotView, PeerCachesAreKeyedByView) {
  EXPECT_EQ(peer_cache_stem("/c", "OpenCV DPM person", "../shared/data/pennfudan/", View::kRobot),
            "/c/opencv_dpm_person_pennfudan_robot");
  EXPECT_EQ(peer_cache_stem("/c", "OpenCV DPM person", "../shared/data/pennfudan", View::kFull),
            "/c/opencv_dpm_person_pennfudan_full");
  EXPECT_EQ(peer_cache_stem("", "x", "d", View::kFull), "");
}

// FudanPed00009 (465 x 441; its two people, 1-based (306,138)-(453,430) and (157,124)-(298,398),
// waists at 137 + 146.5 and 123 + 137.5): cut at 284. The detector must run on the cut image:
// windows at its bottom edge see padding where the full image has pixels, so the robot run is
// not the full run filtered; and nothing can be found from rows that are not there.
TEST(RobotView, TheDetectorRunsOnTheCutImage) {
  AnnotatedImage img;
  img.image_path = test::data_path("golden/pennfudan_dev/FudanPed00009.ppm");
  img.width = 465, img.height = 441;
  img.persons = {Box{305, 137, 148, 293}, Box{156, 123, 142, 275}};
  ASSERT_EQ(robot_cut_row(img.persons), 284);
  const std::string blob = test::data_path("../models/shipped/ubd_upperbody_b.ubm");
  std::vector<std::vector<Detection>> full, robot;
  double ms = 0;
  std::string err;
  ASSERT_TRUE(run_blob_over_set(blob, {img}, View::kFull, &full, &ms, &err)) << err;
  ASSERT_TRUE(run_blob_over_set(blob, {img}, View::kRobot, &robot, &ms, &err)) << err;
  ASSERT_FALSE(robot[0].empty());
  int full_reaching_below = 0, robot_not_in_full = 0;
  for (const auto& d : full[0]) full_reaching_below += d.box.y + d.box.h > 284 ? 1 : 0;
  for (const auto& r : robot[0]) {
    EXPECT_LT(r.box.y, 284.f);
    bool same = false;
    for (const auto& f : full[0])
      same |= f.box.x == r.box.x && f.box.y == r.box.y && f.box.w == r.box.w && f.score == r.score;
    robot_not_in_full += same ? 0 : 1;
  }
  EXPECT_GT(full_reaching_below, 0);
  EXPECT_GT(robot_not_in_full, 0) << "robot-view detections are a subset of the full view's: not re-run?";
}

}  // namespace
}  // namespace ubd::eval
