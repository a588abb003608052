#include "models/common/person_extent.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace ubd::common {
namespace {

constexpr double kColourDistance = 14.0;  // Lab units: further from every border colour = foreground
constexpr int kRowWindow = 6;             // border colours of rows within this distance
constexpr double kHeadFraction = 0.25;    // of the central half's pixels, for the head-top row
constexpr double kFeetFraction = 0.10;    // of the central 60%, for the last foot row
constexpr double kTorsoColumn = 0.5;      // fraction of torso rows a column must be foreground in

}  // namespace

PersonExtent measure_person_extent(const cv::Mat& bgr, std::vector<double>* profile) {
  PersonExtent e;
  const int w = bgr.cols, h = bgr.rows;
  if (w < 8 || h < 16 || bgr.type() != CV_8UC3) return e;
  cv::Mat f, lab;
  bgr.convertTo(f, CV_32FC3, 1.0 / 255.0);
  cv::cvtColor(f, lab, cv::COLOR_BGR2Lab);
  const int k = std::max(1, w / 16);  // border columns per side
  cv::Mat fg(h, w, CV_8U, cv::Scalar(0));
  for (int y = 0; y < h; ++y) {
    const int y0 = std::max(0, y - kRowWindow), y1 = std::min(h - 1, y + kRowWindow);
    for (int x = k; x < w - k; ++x) {
      const cv::Vec3f p = lab.at<cv::Vec3f>(y, x);
      double best = 1e9;
      for (int yy = y0; yy <= y1 && best > kColourDistance; ++yy)
        for (int j = 0; j < 2 * k; ++j) {
          const int xx = j < k ? j : w - 1 - (j - k);
          const cv::Vec3f q = lab.at<cv::Vec3f>(yy, xx);
          const double d = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                                     (p[2] - q[2]) * (p[2] - q[2]));
          best = std::min(best, d);
        }
      fg.at<uchar>(y, x) = best > kColourDistance ? 1 : 0;
    }
  }
  auto row_fraction = [&](int y, double from, double to) {
    const int a = static_cast<int>(std::lround(from * w)), b = static_cast<int>(std::lround(to * w));
    int n = 0;
    for (int x = a; x < b; ++x) n += fg.at<uchar>(y, x);
    return static_cast<double>(n) / std::max(1, b - a);
  };
  if (profile) {
    profile->assign(static_cast<std::size_t>(h), 0.0);
    for (int y = 0; y < h; ++y) (*profile)[static_cast<std::size_t>(y)] = row_fraction(y, 0.25, 0.75);
  }
  int top = -1, bottom = -1;
  for (int y = 0; y < h && top < 0; ++y)
    if (row_fraction(y, 0.25, 0.75) >= kHeadFraction) top = y;
  for (int y = h - 1; y >= 0 && bottom < 0; --y)
    if (row_fraction(y, 0.2, 0.8) >= kFeetFraction) bottom = y + 1;
  if (top < 0 || bottom <= top + h / 4) return e;
  const int t0 = top + static_cast<int>(0.2 * (bottom - top)), t1 = top + static_cast<int>(0.5 * (bottom - top));
  int left = -1, right = -1;
  for (int x = 0; x < w; ++x) {
    int n = 0;
    for (int y = t0; y < t1; ++y) n += fg.at<uchar>(y, x);
    if (n >= kTorsoColumn * (t1 - t0)) {
      if (left < 0) left = x;
      right = x + 1;
    }
  }
  if (left < 0) left = k, right = w - k;
  e.found = true;
  e.top = top, e.bottom = bottom, e.left = left, e.right = right;
  return e;
}

}  // namespace ubd::common
