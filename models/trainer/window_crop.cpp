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
  const int cw = g.crop_w(), ch = g.crop_h();
  const double s = static_cast<double>(object.w) / g.object_w;  // image pixels per window pixel
  const double cx = object.x + 0.5 * object.w, cy = object.y + 0.5 * object.h;
  cv::Mat out;
  if (angle_deg == 0.0 && std::abs(s - 1.0) <= kNativeScaleTolerance) {
    const int x0 = static_cast<int>(std::lround(cx - 0.5 * cw)), y0 = static_cast<int>(std::lround(cy - 0.5 * ch));
    const int l = std::max(0, -x0), t = std::max(0, -y0);
    const int r = std::max(0, x0 + cw - image.cols), b = std::max(0, y0 + ch - image.rows);
    if (cw - l - r <= 0 || ch - t - b <= 0) return cv::Mat();  // wholly outside the image
    cv::copyMakeBorder(image(cv::Rect(x0 + l, y0 + t, cw - l - r, ch - t - b)), out, t, b, l, r, cv::BORDER_REPLICATE);
  } else if (s > kAreaResampleAbove && angle_deg == 0.0) {
    // Integer region around the centre, replicated where it leaves the image, then averaged.
    const double side_w = cw * s, side_h = ch * s;
    const int x0 = static_cast<int>(std::lround(cx - 0.5 * side_w)),
              y0 = static_cast<int>(std::lround(cy - 0.5 * side_h));
    const int nw = static_cast<int>(std::lround(side_w)), nh = static_cast<int>(std::lround(side_h));
    const int l = std::max(0, -x0), t = std::max(0, -y0);
    const int r = std::max(0, x0 + nw - image.cols), b = std::max(0, y0 + nh - image.rows);
    if (nw - l - r <= 0 || nh - t - b <= 0) return cv::Mat();  // wholly outside the image
    cv::Mat region;
    if (l || t || r || b) {
      cv::Mat inside = image(cv::Rect(x0 + l, y0 + t, nw - l - r, nh - t - b));
      cv::copyMakeBorder(inside, region, t, b, l, r, cv::BORDER_REPLICATE);
    } else {
      region = image(cv::Rect(x0, y0, nw, nh));
    }
    cv::resize(region, out, cv::Size(cw, ch), 0, 0, cv::INTER_AREA);
  } else {
    // Destination pixel centre (u + .5) maps to centre + A (u + .5 - c/2), A = s * R(angle).
    const double a = angle_deg * kPi / 180.0;
    const double ca = s * std::cos(a), sa = s * std::sin(a);
    const double hw = 0.5 * cw, hh = 0.5 * ch;
    cv::Matx23d m(ca, -sa, 0, sa, ca, 0);
    m(0, 2) = cx - 0.5 + ca * (0.5 - hw) - sa * (0.5 - hh);
    m(1, 2) = cy - 0.5 + sa * (0.5 - hw) + ca * (0.5 - hh);
    cv::warpAffine(image, out, m, cv::Size(cw, ch), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
  }
  if (mirror) cv::flip(out, out, 1);
  return out;
}

}  // namespace ubd::train
