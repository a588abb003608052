#include "models/common/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/cli/command.h"
#include "engine/cli/output_file.h"

namespace ubd::plot {
namespace {

constexpr int kMarginLeft = 80, kMarginRight = 30, kMarginTop = 50, kMarginBottom = 60;
const cv::Scalar kBlack(0, 0, 0), kGrid(225, 225, 225), kWhite(255, 255, 255);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

// Distinct colours (BGR) for up to 10 curves, then repeated.
const cv::Scalar kPalette[] = {{180, 119, 31}, {14, 127, 255},  {44, 160, 44},   {40, 39, 214},  {189, 103, 148},
                               {75, 86, 140},  {194, 119, 227}, {127, 127, 127}, {34, 189, 188}, {207, 190, 23}};

struct Axis {
  double lo, hi;
  bool log;
  int p0, p1;  // pixel positions of lo and hi
  double to_pixel(double v) const {
    const double t = log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) : (v - lo) / (hi - lo);
    return p0 + t * (p1 - p0);
  }
};

std::vector<double> auto_ticks(double lo, double hi, bool log) {
  std::vector<double> t;
  if (log) {
    for (double e = std::floor(std::log10(lo)); e <= std::ceil(std::log10(hi)); e += 1.0) {
      const double v = std::pow(10.0, e);
      if (v >= lo * 0.999 && v <= hi * 1.001) t.push_back(v);
    }
  } else {
    const double step = std::pow(10.0, std::floor(std::log10((hi - lo) / 5.0)));
    const double nice = (hi - lo) / step > 10 ? step * 2 : step;
    for (double v = std::ceil(lo / nice) * nice; v <= hi + 1e-12; v += nice) t.push_back(v);
  }
  return t;
}

std::string tick_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void centred_text(cv::Mat& img, const std::string& s, cv::Point centre, double scale, int thickness = 1) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(s, kFont, scale, thickness, &base);
  cv::putText(img, s, cv::Point(centre.x - sz.width / 2, centre.y + sz.height / 2), kFont, scale, kBlack, thickness,
              cv::LINE_AA);
}

// Encoded in memory and written through an OutputFile, so that a plot is complete or absent.
bool save(const cv::Mat& img, const std::string& path, std::string* error) {
  const std::size_t dot = path.find_last_of('.');
  const std::string ext = dot == std::string::npos ? std::string(".png") : path.substr(dot);
  std::vector<unsigned char> bytes;
  std::string why;
  try {
    if (!cv::imencode(ext, img, bytes)) why = "cannot encode '" + path + "'";
  } catch (const cv::Exception& e) {
    why = cli::one_line(e.what());
  }
  if (why.empty() && !cli::write_file_atomically(path, std::string(bytes.begin(), bytes.end()), &why) && why.empty())
    why = "cannot write '" + path + "'";
  if (!why.empty() && error) *error = why;
  return why.empty();
}

// Length of the curves' polylines (image pixels) inside `r`, sampled every pixel or so.
double curve_length_inside(const cv::Rect& r, const std::vector<std::vector<cv::Point>>& curves) {
  double inside = 0;
  for (const auto& pts : curves) {
    if (pts.size() == 1 && r.contains(pts[0])) inside += 1;
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const cv::Point2d a(pts[i - 1]), b(pts[i]);
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      const int steps = std::max(1, static_cast<int>(std::ceil(len)));
      for (int k = 0; k <= steps; ++k) {
        const cv::Point2d p = a + (b - a) * (static_cast<double>(k) / steps);
        if (r.contains(cv::Point(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)))))
          inside += len / steps;
      }
    }
  }
  return inside;
}

// A legend box of `size` in the corner of `area` (5 px in) that covers the least curve;
// top-right on a tie.
cv::Rect legend_box(const cv::Rect& area, const cv::Size& size, const std::vector<std::vector<cv::Point>>& curves) {
  const int left = area.x + 5, right = area.x + area.width - 5 - size.width;
  const int top = area.y + 6, bottom = area.y + area.height - 6 - size.height;
  const cv::Rect corners[] = {{right, top, size.width, size.height},
                              {left, top, size.width, size.height},
                              {right, bottom, size.width, size.height},
                              {left, bottom, size.width, size.height}};
  cv::Rect best = corners[0];
  double best_cover = curve_length_inside(best, curves);
  for (const cv::Rect& r : corners) {
    const double cover = curve_length_inside(r, curves);
    if (cover < best_cover) {
      best = r;
      best_cover = cover;
    }
  }
  return best;
}

}  // namespace

bool write_line_chart(const LineChart& c, const std::string& png_path, std::string* error) {
  if (c.x_max <= c.x_min || c.y_max <= c.y_min || (c.log_x && c.x_min <= 0) || (c.log_y && c.y_min <= 0)) {
    if (error) *error = "bad axis range";
    return false;
  }
  cv::Mat img(c.height, c.width, CV_8UC3, kWhite);
  const Axis ax{c.x_min, c.x_max, c.log_x, kMarginLeft, c.width - kMarginRight};
  const Axis ay{c.y_min, c.y_max, c.log_y, c.height - kMarginBottom, kMarginTop};

  const auto xt = c.x_ticks.empty() ? auto_ticks(c.x_min, c.x_max, c.log_x) : c.x_ticks;
  const auto yt = c.y_ticks.empty() ? auto_ticks(c.y_min, c.y_max, c.log_y) : c.y_ticks;
  for (double v : xt) {
    const int px = static_cast<int>(std::lround(ax.to_pixel(v)));
    cv::line(img, {px, ay.p1}, {px, ay.p0}, kGrid);
    centred_text(img, tick_text(v), {px, ay.p0 + 16}, 0.45);
  }
  for (double v : yt) {
    const int py = static_cast<int>(std::lround(ay.to_pixel(v)));
    cv::line(img, {ax.p0, py}, {ax.p1, py}, kGrid);
    int base = 0;
    const cv::Size sz = cv::getTextSize(tick_text(v), kFont, 0.45, 1, &base);
    cv::putText(img, tick_text(v), {ax.p0 - sz.width - 6, py + sz.height / 2}, kFont, 0.45, kBlack, 1, cv::LINE_AA);
  }
  cv::rectangle(img, {ax.p0, ay.p1}, {ax.p1, ay.p0}, kBlack);

  // Curves are clipped to the plot rectangle.
  const cv::Rect plot_area(ax.p0, ay.p1, ax.p1 - ax.p0 + 1, ay.p0 - ay.p1 + 1);
  cv::Mat area = img(plot_area);
  std::vector<std::vector<cv::Point>> curves;  // in image coordinates, for the legend placement
  for (std::size_t s = 0; s < c.series.size(); ++s) {
    const Series& ser = c.series[s];
    const cv::Scalar colour = kPalette[s % (sizeof kPalette / sizeof kPalette[0])];
    std::vector<cv::Point> pts;
    for (std::size_t i = 0; i < std::min(ser.x.size(), ser.y.size()); ++i) {
      if ((c.log_x && ser.x[i] <= 0) || (c.log_y && ser.y[i] <= 0)) continue;
      pts.emplace_back(static_cast<int>(std::lround(ax.to_pixel(ser.x[i]))) - plot_area.x,
                       static_cast<int>(std::lround(ay.to_pixel(ser.y[i]))) - plot_area.y);
    }
    if (pts.size() >= 2) cv::polylines(area, pts, false, colour, 2, cv::LINE_AA);
    if (pts.size() == 1) cv::circle(area, pts[0], 3, colour, cv::FILLED, cv::LINE_AA);
    for (cv::Point& p : pts) p += plot_area.tl();
    curves.push_back(std::move(pts));
  }
  // Legend in an opaque box drawn over the curves (so labels stay readable), in the corner
  // of the plot that hides the least of them (MR-FPPI curves end top-right, ROC-like ones
  // bottom-right).
  int label_w = 0;
  for (const Series& ser : c.series) {
    int base = 0;
    label_w = std::max(label_w, cv::getTextSize(ser.label, kFont, 0.45, 1, &base).width);
  }
  if (!c.series.empty()) {
    const cv::Size size(std::min(ax.p1 - ax.p0 - 10, label_w + 45), 20 * static_cast<int>(c.series.size()) + 8);
    const cv::Rect box = legend_box(plot_area, size, curves);
    cv::rectangle(img, box, kWhite, cv::FILLED);
    cv::rectangle(img, box, cv::Scalar(160, 160, 160));
    for (std::size_t s = 0; s < c.series.size(); ++s) {
      const cv::Scalar colour = kPalette[s % (sizeof kPalette / sizeof kPalette[0])];
      const int ly = box.y + 14 + static_cast<int>(s) * 20;
      cv::line(img, {box.x + 8, ly}, {box.x + 33, ly}, colour, 2, cv::LINE_AA);
      cv::putText(img, c.series[s].label, {box.x + 40, ly + 5}, kFont, 0.45, kBlack, 1, cv::LINE_AA);
    }
  }
  centred_text(img, c.title, {c.width / 2, 22}, 0.6, 1);
  centred_text(img, c.x_label, {(ax.p0 + ax.p1) / 2, c.height - 18}, 0.5);
  // Vertical y label: draw horizontally on a strip and rotate it.
  if (!c.y_label.empty()) {
    int base = 0;
    const cv::Size sz = cv::getTextSize(c.y_label, kFont, 0.5, 1, &base);
    cv::Mat strip(sz.height + 8, sz.width + 8, CV_8UC3, kWhite);
    cv::putText(strip, c.y_label, {4, sz.height + 2}, kFont, 0.5, kBlack, 1, cv::LINE_AA);
    cv::Mat rotated;
    cv::rotate(strip, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
    const int y0 = std::max(0, (ay.p0 + ay.p1) / 2 - rotated.rows / 2);
    if (y0 + rotated.rows <= img.rows && rotated.cols + 4 <= img.cols)
      rotated.copyTo(img(cv::Rect(4, y0, rotated.cols, rotated.rows)));
  }
  return save(img, png_path, error);
}

bool write_heat_map(const HeatMap& m, const std::string& png_path, std::string* error) {
  const std::size_t rows = m.row_labels.size(), cols = m.col_labels.size();
  if (rows == 0 || cols == 0 || m.values.size() != rows * cols) {
    if (error) *error = "heat map: values do not match the labels";
    return false;
  }
  const int left = 70, top = 60, bottom = 50, right = 20;
  const int w = left + static_cast<int>(cols) * m.cell + right, h = top + static_cast<int>(rows) * m.cell + bottom;
  cv::Mat img(h, w, CV_8UC3, kWhite);
  const double global_max = std::max(1e-12, *std::max_element(m.values.begin(), m.values.end()));
  for (std::size_t r = 0; r < rows; ++r) {
    double row_sum = 0;
    for (std::size_t k = 0; k < cols; ++k) row_sum += m.values[r * cols + k];
    for (std::size_t k = 0; k < cols; ++k) {
      const double v = m.values[r * cols + k];
      const double t = m.normalise_rows ? (row_sum > 0 ? v / row_sum : 0.0) : v / global_max;
      // White -> dark blue.
      const cv::Scalar colour(255 - 100 * t, 255 - 200 * t, 255 - 230 * t);
      const cv::Point p0(left + static_cast<int>(k) * m.cell, top + static_cast<int>(r) * m.cell);
      cv::rectangle(img, p0, p0 + cv::Point(m.cell, m.cell), colour, cv::FILLED);
      cv::rectangle(img, p0, p0 + cv::Point(m.cell, m.cell), kGrid);
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", v);
      int base = 0;
      const cv::Size sz = cv::getTextSize(buf, kFont, 0.45, 1, &base);
      cv::putText(img, buf, p0 + cv::Point((m.cell - sz.width) / 2, (m.cell + sz.height) / 2), kFont, 0.45,
                  t > 0.6 ? kWhite : kBlack, 1, cv::LINE_AA);
    }
    centred_text(img, m.row_labels[r], {left / 2, top + static_cast<int>(r) * m.cell + m.cell / 2}, 0.5);
  }
  for (std::size_t k = 0; k < cols; ++k)
    centred_text(img, m.col_labels[k], {left + static_cast<int>(k) * m.cell + m.cell / 2, top - 12}, 0.5);
  centred_text(img, m.title, {w / 2, 18}, 0.55);
  centred_text(img, m.x_label, {left + static_cast<int>(cols) * m.cell / 2, h - 20}, 0.5);
  if (!m.y_label.empty()) cv::putText(img, m.y_label, {4, h - 20}, kFont, 0.45, kBlack, 1, cv::LINE_AA);
  return save(img, png_path, error);
}

}  // namespace ubd::plot
