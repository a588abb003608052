#include "models/trainer/training_windows.h"

#include <cmath>
#include <random>

#include <opencv2/imgcodecs.hpp>

#include "models/eval/annotation.h"

namespace ubd::train {
namespace {

constexpr double kTorsoTop = 0.30, kLegsTop = 0.55;  // square tops, fraction of person height
constexpr double kFitTolerance = 1.0;                // pixels the padded window may overhang
// Wrong squares around the upper body, as fractions of its side: side, top offset, sideways
// offset (see training_windows.h). IoU with the upper body 0.25, 0.36, 0.49, 0.36, 0.38, 0.38.
struct PartLayout {
  double side, top, dx;
};
constexpr PartLayout kNestedLayouts[] = {
    {0.5, 0.25, 0.0},  {0.6, 0.12, 0.0},  {0.7, 0.12, 0.0},  // head-to-chest, as mistaken on side views
    {0.6, 0.40, 0.0},                                        // over the chest
    {1.0, 0.0, -0.45}, {1.0, 0.0, 0.45},                     // shifted sideways
};

// Size of an image without decoding all of it when the codec allows; decodes otherwise.
bool image_size(const std::string& path, int* w, int* h, std::string* error) {
  cv::Mat m = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (m.empty()) {
    *error = "cannot read image " + path;
    return false;
  }
  *w = m.cols, *h = m.rows;
  return true;
}

Box person_box(int width, int height) {
  const double top = (height - kInriaWindowHeight) / 2 + kInriaTopMargin;
  return Box{static_cast<float>(width / 2.0 - kInriaPersonHeight * eval::kUpperBodySidePerHeight / 2), static_cast<float>(top),
             static_cast<float>(kInriaPersonHeight * eval::kUpperBodySidePerHeight), static_cast<float>(kInriaPersonHeight)};
}

}  // namespace

Box inria_upper_body(int width, int height) {
  const Box p = person_box(width, height);
  const float side = p.w;  // person_box's width is the square side already
  return Box{p.x, p.y, side, side};
}

bool positive_jobs(const std::vector<std::string>& paths, int image_offset, const std::vector<double>& rotations,
                   bool mirror, const WindowGeometry& g, std::vector<WindowJob>* jobs, std::string* error) {
  for (std::size_t i = 0; i < paths.size(); ++i) {
    int w, h;
    if (!image_size(paths[i], &w, &h, error)) return false;
    const Box ub = inria_upper_body(w, h);
    const double padded = ub.w * g.padded / g.object;
    const double cx = ub.x + ub.w / 2, cy = ub.y + ub.h / 2;
    if (cx - padded / 2 < -kFitTolerance || cy - padded / 2 < -kFitTolerance ||
        cx + padded / 2 > w + kFitTolerance || cy + padded / 2 > h + kFitTolerance) {
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "positive crop %s (%dx%d) cannot hold the %d px padded model window (%.0f px around its "
                    "%.1f px upper body)",
                    paths[i].c_str(), w, h, g.padded, padded, ub.w);
      *error = buf;
      return false;
    }
    for (double a : rotations)
      for (int m = 0; m < (mirror ? 2 : 1); ++m)
        jobs->push_back(WindowJob{image_offset + static_cast<int>(i), ub, a, m == 1});
  }
  return true;
}

std::vector<Box> nested_part_squares(const Box& ub) {
  std::vector<Box> out;
  const double a = ub.w;
  for (const PartLayout& l : kNestedLayouts) {
    const double side = l.side * a;
    out.push_back(Box{static_cast<float>(ub.x + 0.5 * (a - side) + l.dx * a), static_cast<float>(ub.y + l.top * a),
                      static_cast<float>(side), static_cast<float>(side)});
  }
  return out;
}

void person_part_jobs(const std::vector<std::string>& paths, int image_offset, bool nested,
                      std::vector<WindowJob>* jobs) {
  // Sizes are those of the positive crops (already checked by positive_jobs).
  for (std::size_t i = 0; i < paths.size(); ++i) {
    int w = 0, h = 0;
    std::string ignored;
    if (!image_size(paths[i], &w, &h, &ignored)) continue;
    const Box p = person_box(w, h);
    for (double top : {kTorsoTop, kLegsTop}) {
      const Box sq{p.x, static_cast<float>(p.y + top * p.h), p.w, p.w};
      jobs->push_back(WindowJob{image_offset + static_cast<int>(i), sq, 0.0, false});
    }
    if (!nested) continue;
    for (const Box& sq : nested_part_squares(inria_upper_body(w, h)))
      jobs->push_back(WindowJob{image_offset + static_cast<int>(i), sq, 0.0, false});
  }
}

bool random_negative_jobs(const std::vector<std::string>& paths, int image_offset, int count, std::uint64_t seed,
                          const WindowGeometry& g, std::vector<WindowJob>* jobs, std::string* error) {
  const std::size_t n = paths.size();
  for (std::size_t i = 0; i < n; ++i) {
    int w, h;
    if (!image_size(paths[i], &w, &h, error)) return false;
    if (w < g.padded || h < g.padded) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "negative image %s (%dx%d) is smaller than the %d px model window",
                    paths[i].c_str(), w, h, g.padded);
      *error = buf;
      return false;
    }
    const int share = static_cast<int>(count / n + (i < count % n ? 1 : 0));
    std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + i);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double max_object = std::min(w, h) * static_cast<double>(g.object) / g.padded;
    for (int k = 0; k < share; ++k) {
      const double side = g.object * std::exp(u(rng) * std::log(max_object / g.object));
      const double padded = side * g.padded / g.object;
      const double cx = padded / 2 + u(rng) * (w - padded), cy = padded / 2 + u(rng) * (h - padded);
      jobs->push_back(WindowJob{image_offset + static_cast<int>(i),
                                Box{static_cast<float>(cx - side / 2), static_cast<float>(cy - side / 2),
                                    static_cast<float>(side), static_cast<float>(side)},
                                0.0, false});
    }
  }
  return true;
}

}  // namespace ubd::train
