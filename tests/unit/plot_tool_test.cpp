// models/common: plots are real PNGs with the curves drawn where the axes say.
#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#include "models/common/plot.h"
#include "tests/support/temp_path.h"

namespace ubd::plot {
namespace {

// The chart written to a temporary PNG and read back (empty, with a failure, when not written).
cv::Mat drawn(const LineChart& c, const std::string& file_name) {
  const std::string path = test::temp_path(file_name);
  std::string err;
  EXPECT_TRUE(write_line_chart(c, path, &err)) << err;
  const cv::Mat img = cv::imread(path);
  std::remove(path.c_str());
  return img;
}

// Whether `coloured` holds for a pixel within 3 px of (cx, cy).
template <typename Colour>
bool coloured_near(const cv::Mat& img, int cx, int cy, Colour coloured) {
  bool any = false;
  for (int dy = -3; dy <= 3; ++dy)
    for (int dx = -3; dx <= 3; ++dx) any |= coloured(img.at<cv::Vec3b>(cy + dy, cx + dx));
  return any;
}

TEST(Plot, LogLogChartDrawsCurveInsideAxes) {
  LineChart c;
  c.title = "miss rate vs FPPI";
  c.log_x = c.log_y = true;
  c.x_min = 1e-2, c.x_max = 1, c.y_min = 0.05, c.y_max = 1;
  c.series.push_back({"line", {1e-2, 1}, {1, 0.05}});
  const cv::Mat img = drawn(c, "ubd_chart.png");
  ASSERT_EQ(img.cols, 800);
  ASSERT_EQ(img.rows, 600);
  // The diagonal from top-left to bottom-right passes through the plot's centre: not white there.
  const int cx = (80 + 770) / 2, cy = (50 + 540) / 2;
  EXPECT_TRUE(coloured_near(img, cx, cy, [](const cv::Vec3b& p) { return p != cv::Vec3b(255, 255, 255); }));
}

// MR-FPPI curves run along the top and end top-right: the legend box goes to a corner
// where it hides no curve, so the curve's right end stays visible.
TEST(Plot, LegendLeavesTheCurvesEndVisible) {
  LineChart c;
  c.log_x = c.log_y = true;
  c.x_min = 1e-2, c.x_max = 1, c.y_min = 0.05, c.y_max = 1;
  c.series.push_back({"line", {1e-2, 1}, {1, 0.9}});
  const cv::Mat img = drawn(c, "ubd_legend.png");
  ASSERT_FALSE(img.empty());
  // The curve at x = 0.8: column 80 + 0.9515 * 690, row 50 + 0.9515 * 17.2 (log axes; the
  // 80 / 30 / 50 / 60 px margins of an 800x600 chart in plot.cpp), where a top-right legend
  // would sit.
  const int cx = 736, cy = 66;
  // The palette colour, not white, grey or black.
  EXPECT_TRUE(coloured_near(img, cx, cy, [](const cv::Vec3b& p) { return p[0] != p[1] || p[1] != p[2]; }));
}

TEST(Plot, RejectsBadRangesAndMismatchedHeatMaps) {
  LineChart c;
  c.log_x = true;
  c.x_min = 0;  // log axis cannot start at 0
  std::string err;
  EXPECT_FALSE(write_line_chart(c, test::temp_path("x.png"), &err));
  HeatMap m;
  m.row_labels = {"a", "b"};
  m.col_labels = {"a", "b"};
  m.values = {1, 2, 3};
  EXPECT_FALSE(write_heat_map(m, test::temp_path("y.png"), &err));
  m.values = {3, 1, 0, 4};
  EXPECT_TRUE(write_heat_map(m, test::temp_path("y.png"), &err)) << err;
}

}  // namespace
}  // namespace ubd::plot
