#include "models/trainer/window_crop.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace ubd::train {
namespace {
constexpr double kAreaResampleAbove = 1.5;  // image pixels per window pixel
// Unrotated windows within this scale of 1 are cut pixel for pixel (see window_crop.h).
constexpr double kNativeScaleTolerance = 0.03;
constexpr double kPi = 3.14159265358979323846;
}  // namespace

cv::Mat cut_window(const cv::Mat& image, const Box& object, const WindowGeometry& g, double angle_deg, bool mirror) {
  const int c = g.crop();
  const double s = static_cast<double>(object.w) / g.object;  // image pixels per window pixel
  const double cx = object.x + 0.5 * object.w, cy = object.y + 0.5 * object.h;
  cv::Mat out;
  if (angle_deg == 0.0 && std::abs(s - 1.0) <= kNativeScaleTolerance) {
    const int x0 = static_cast<int>(std::lround(cx - 0.5 * c)), y0 = static_cast<int>(std::lround(cy - 0.5 * c));
    const int l = std::max(0, -x0), t = std::max(0, -y0);
    const int r = std::max(0, x0 + c - image.cols), b = std::max(0, y0 + c - image.rows);
    if (c - l - r <= 0 || c - t - b <= 0) return cv::Mat();  // wholly outside the image
    cv::copyMakeBorder(image(cv::Rect(x0 + l, y0 + t, c - l - r, c - t - b)), out, t, b, l, r, cv::BORDER_REPLICATE);
  } else if (s > kAreaResampleAbove && angle_deg == 0.0) {
    // Integer region around the centre, replicated where it leaves the image, then averaged.
    const double side = c * s;
    const int x0 = static_cast<int>(std::lround(cx - 0.5 * side)), y0 = static_cast<int>(std::lround(cy - 0.5 * side));
    const int n = static_cast<int>(std::lround(side));
    const int l = std::max(0, -x0), t = std::max(0, -y0);
    const int r = std::max(0, x0 + n - image.cols), b = std::max(0, y0 + n - image.rows);
    if (n - l - r <= 0 || n - t - b <= 0) return cv::Mat();  // wholly outside the image
    cv::Mat region;
    if (l || t || r || b) {
      cv::Mat inside = image(cv::Rect(x0 + l, y0 + t, n - l - r, n - t - b));
      cv::copyMakeBorder(inside, region, t, b, l, r, cv::BORDER_REPLICATE);
    } else {
      region = image(cv::Rect(x0, y0, n, n));
    }
    cv::resize(region, out, cv::Size(c, c), 0, 0, cv::INTER_AREA);
  } else {
    // Destination pixel centre (u + .5) maps to centre + A (u + .5 - c/2), A = s * R(angle).
    const double a = angle_deg * kPi / 180.0;
    const double ca = s * std::cos(a), sa = s * std::sin(a);
    const double h = 0.5 * c;
    cv::Matx23d m(ca, -sa, 0, sa, ca, 0);
    m(0, 2) = cx - 0.5 + ca * (0.5 - h) - sa * (0.5 - h);
    m(1, 2) = cy - 0.5 + sa * (0.5 - h) + ca * (0.5 - h);
    cv::warpAffine(image, out, m, cv::Size(c, c), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
  }
  if (mirror) cv::flip(out, out, 1);
  return out;
}

}  // namespace ubd::train
