// models/common: plots are real PNGs with the curves drawn where the axes say.
#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#include "models/common/plot.h"

namespace ubd::plot {
namespace {

TEST(Plot, LogLogChartDrawsCurveInsideAxes) {
  LineChart c;
  c.title = "miss rate vs FPPI";
  c.log_x = c.log_y = true;
  c.x_min = 1e-2, c.x_max = 1, c.y_min = 0.05, c.y_max = 1;
  c.series.push_back({"line", {1e-2, 1}, {1, 0.05}});
  const std::string path = ::testing::TempDir() + "/ubd_chart.png";
  std::string err;
  ASSERT_TRUE(write_line_chart(c, path, &err)) << err;
  const cv::Mat img = cv::imread(path);
  ASSERT_EQ(img.cols, 800);
  ASSERT_EQ(img.rows, 600);
  // The diagonal from top-left to bottom-right passes through the plot's centre: not white there.
  const int cx = (80 + 770) / 2, cy = (50 + 540) / 2;
  bool coloured = false;
  for (int dy = -3; dy <= 3; ++dy)
    for (int dx = -3; dx <= 3; ++dx) coloured |= img.at<cv::Vec3b>(cy + dy, cx + dx) != cv::Vec3b(255, 255, 255);
  EXPECT_TRUE(coloured);
  std::remove(path.c_str());
}

TEST(Plot, RejectsBadRangesAndMismatchedHeatMaps) {
  LineChart c;
  c.log_x = true;
  c.x_min = 0;  // log axis cannot start at 0
  std::string err;
  EXPECT_FALSE(write_line_chart(c, ::testing::TempDir() + "/x.png", &err));
  HeatMap m;
  m.row_labels = {"a", "b"};
  m.col_labels = {"a", "b"};
  m.values = {1, 2, 3};
  EXPECT_FALSE(write_heat_map(m, ::testing::TempDir() + "/y.png", &err));
  m.values = {3, 1, 0, 4};
  EXPECT_TRUE(write_heat_map(m, ::testing::TempDir() + "/y.png", &err)) << err;
}

}  // namespace
}  // namespace ubd::plot
