#include "models/trainer/training_windows.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <opencv2/imgcodecs.hpp>

#include "engine/core/upper_body.h"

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
    {0.5, 0.25, 0.0},  {0.6, 0.12, 0.0}, {0.7, 0.12, 0.0},  // head-to-chest, as mistaken on side views
    {0.6, 0.40, 0.0},                                       // over the chest
    {1.0, 0.0, -0.45}, {1.0, 0.0, 0.45},                    // shifted sideways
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

// Full-body part boxes: scale of the person box, top-aligned, and sideways shift in widths.
constexpr PartLayout kFullBodyParts[] = {{0.5, 0.0, 0.0}, {0.65, 0.0, 0.0}, {1.0, 0.0, -0.6}, {1.0, 0.0, 0.6}};
// Near misses of the upper-body square (side, top offset, sideways offset; fractions of it).
constexpr PartLayout kNearMissLayouts[] = {{1.45, -0.1, 0.0}, {1.0, -0.4, 0.0}, {1.0, 0.4, 0.0}};
// Smaller squares lower on the body (chest and belly; IoU 0.25, 0.19, 0.42, 0.26, 0.41, 0.24).
constexpr PartLayout kLowerPartLayouts[] = {{0.5, 0.4, 0.0},   {0.5, 0.6, 0.0}, {0.65, 0.3, 0.0},
                                            {0.65, 0.55, 0.0}, {0.8, 0.4, 0.0}, {0.8, 0.6, 0.0}};

Box person_box(int width, int height) {
  const double top = (height - kInriaWindowHeight) / 2 + kInriaTopMargin;
  const double width_px = kInriaPersonHeight * kUpperBodySidePerHeight;
  return Box{static_cast<float>(width / 2.0 - width_px / 2), static_cast<float>(top), static_cast<float>(width_px),
             static_cast<float>(kInriaPersonHeight)};
}

std::vector<Box> layout_boxes(const Box& ref, const PartLayout* layouts, std::size_t n) {
  std::vector<Box> out;
  const double a = ref.w, b = ref.h;
  for (std::size_t i = 0; i < n; ++i) {
    const PartLayout& l = layouts[i];
    const double w = l.side * a, h = l.side * b;
    out.push_back(Box{static_cast<float>(ref.x + 0.5 * (a - w) + l.dx * a), static_cast<float>(ref.y + l.top * b),
                      static_cast<float>(w), static_cast<float>(h)});
  }
  return out;
}

template <std::size_t N>
std::vector<Box> layout_boxes(const Box& ref, const PartLayout (&layouts)[N]) {
  return layout_boxes(ref, layouts, N);
}

}  // namespace

Box inria_upper_body(int width, int height) {
  const Box p = person_box(width, height);
  const float side = p.w;  // person_box's width is the square side already
  return Box{p.x, p.y, side, side};
}

Box inria_person(int width, int height) { return person_box(width, height); }

Box object_box(WindowShape shape, const WindowGeometry& g, int width, int height) {
  if (shape == WindowShape::kUpperBody) return inria_upper_body(width, height);
  if (shape == WindowShape::kHalfBody) return upper_body_to_half_body(inria_upper_body(width, height), g);
  const Box p = person_box(width, height);
  const double h = p.h / kFullBodyPersonPerObject, w = h * g.object_w / g.object_h;
  const double cx = p.x + 0.5 * p.w;
  return Box{static_cast<float>(cx - 0.5 * w), static_cast<float>(p.y - kFullBodyHeadTopInObject * h),
             static_cast<float>(w), static_cast<float>(h)};
}

Box upper_body_of_person(const Box& p) { return map_to_upper_body(p, UpperBodyMapping{}); }

Box object_box_of_person(WindowShape shape, const WindowGeometry& g, const Box& p) {
  const Box ub = upper_body_of_person(p);
  if (shape == WindowShape::kUpperBody) return ub;
  if (shape == WindowShape::kHalfBody) return upper_body_to_half_body(ub, g);
  const double h = p.h / kFullBodyPersonPerObject, w = h * g.object_w / g.object_h;
  const double cx = p.x + 0.5 * static_cast<double>(p.w);
  return Box{static_cast<float>(cx - 0.5 * w), static_cast<float>(p.y - kFullBodyHeadTopInObject * h),
             static_cast<float>(w), static_cast<float>(h)};
}

Box full_body_to_upper_body(const Box& d) {
  return map_to_upper_body(
      d, UpperBodyMapping{kUpperBodySidePerHeight * kFullBodyPersonPerObject, kFullBodyHeadTopInObject, 0.0});
}

Box upper_body_to_half_body(const Box& square, const WindowGeometry& g) {
  const double h = square.w / kUpperBodySidePerHeight * kHalfBodyObjectPerPerson;
  const double w = h * g.object_w / g.object_h;
  const double cx = square.x + 0.5 * square.w;
  return Box{static_cast<float>(cx - 0.5 * w), square.y, static_cast<float>(w), static_cast<float>(h)};
}

Box half_body_to_upper_body(const Box& d) {
  return map_to_upper_body(d, UpperBodyMapping{kUpperBodySidePerHeight / kHalfBodyObjectPerPerson, 0.0, 0.0});
}

Box padded_window(const Box& o, const WindowGeometry& g) {
  const double s = static_cast<double>(o.w) / g.object_w;
  const double w = g.padded_w * s, h = g.padded_h * s;
  return Box{static_cast<float>(o.x + 0.5 * o.w - 0.5 * w), static_cast<float>(o.y + 0.5 * o.h - 0.5 * h),
             static_cast<float>(w), static_cast<float>(h)};
}

bool positive_jobs(const std::vector<std::string>& paths, int image_offset, const std::vector<double>& rotations,
                   bool mirror, WindowShape shape, const WindowGeometry& g, std::vector<WindowJob>* jobs,
                   std::string* error) {
  for (std::size_t i = 0; i < paths.size(); ++i) {
    int w, h;
    if (!image_size(paths[i], &w, &h, error)) return false;
    const Box ob = object_box(shape, g, w, h);
    const Box pw = padded_window(ob, g);
    if (pw.x < -kFitTolerance || pw.y < -kFitTolerance || pw.x + pw.w > w + kFitTolerance ||
        pw.y + pw.h > h + kFitTolerance) {
      char buf[512];
      std::snprintf(buf, sizeof buf,
                    "positive crop %s (%dx%d) cannot hold the %dx%d px padded model window (%.0fx%.0f px around its "
                    "%.1fx%.1f px object)",
                    paths[i].c_str(), w, h, g.padded_w, g.padded_h, pw.w, pw.h, ob.w, ob.h);
      *error = buf;
      return false;
    }
    for (double a : rotations)
      for (int m = 0; m < (mirror ? 2 : 1); ++m)
        jobs->push_back(WindowJob{image_offset + static_cast<int>(i), ob, a, m == 1});
  }
  return true;
}

std::vector<Box> nested_part_squares(const Box& ub) { return layout_boxes(ub, kNestedLayouts); }

std::vector<Box> near_miss_squares(const Box& ub) { return layout_boxes(ub, kNearMissLayouts); }

std::vector<Box> lower_part_squares(const Box& ub) { return layout_boxes(ub, kLowerPartLayouts); }

std::vector<Box> person_part_boxes(WindowShape shape, const WindowGeometry& g, const PartOptions& parts, const Box& p,
                                   const Box& ub, const Box& object) {
  if (shape == WindowShape::kFullBody) return layout_boxes(object, kFullBodyParts);
  // Half-body parts are the upper-body parts' squares, each grown to the half body it would
  // be the upper body of: the same mistakes of place and scale.
  std::vector<Box> out;
  auto add = [&](const Box& sq) {
    out.push_back(shape == WindowShape::kHalfBody ? upper_body_to_half_body(sq, g) : sq);
  };
  for (double top : {kTorsoTop, kLegsTop}) add(Box{ub.x, static_cast<float>(p.y + top * p.h), ub.w, ub.w});
  if (parts.nested)
    for (const Box& sq : nested_part_squares(ub)) add(sq);
  if (parts.near_miss)
    for (const Box& sq : near_miss_squares(ub)) add(sq);
  if (parts.lower)
    for (const Box& sq : lower_part_squares(ub)) add(sq);
  return out;
}

void person_part_jobs(const std::vector<std::string>& paths, int image_offset, WindowShape shape,
                      const WindowGeometry& g, const PartOptions& parts, std::vector<WindowJob>* jobs) {
  // Sizes are those of the positive crops (already checked by positive_jobs).
  for (std::size_t i = 0; i < paths.size(); ++i) {
    int w = 0, h = 0;
    std::string ignored;
    if (!image_size(paths[i], &w, &h, &ignored)) continue;
    const int image = image_offset + static_cast<int>(i);
    for (const Box& b :
         person_part_boxes(shape, g, parts, person_box(w, h), inria_upper_body(w, h), object_box(shape, g, w, h)))
      jobs->push_back(WindowJob{image, b, 0.0, false});
  }
}

void add_edge_cut_copies(std::vector<WindowJob>* jobs, double fraction, const EdgeCutCells& cells,
                         const WindowGeometry& g, std::uint64_t seed) {
  if (!(fraction > 0.0)) return;
  // By default the cuts the detector can meet: a window overhangs the frame by at most its padding.
  const int max_bottom = std::min(cells.bottom > 0 ? cells.bottom : g.frame_pad_h / g.shrink, g.cells_h() - 1);
  const int max_side = std::min(cells.side > 0 ? cells.side : g.frame_pad_w / g.shrink, g.cells_w() - 1);
  if (max_bottom < 1 && max_side < 1) return;
  std::mt19937_64 rng(seed * 0xD1B54A32D192ED03ull + 0x5EED);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto pick = [&](int n) { return 1 + std::min(n - 1, static_cast<int>(u(rng) * n)); };
  const std::size_t originals = jobs->size();
  for (std::size_t i = 0; i < originals; ++i) {
    const double take = u(rng), kind = u(rng);
    if (take >= fraction) continue;
    WindowJob j = (*jobs)[i];  // a copy: push_back may move the vector
    if ((kind < 2.0 / 3.0 && max_bottom > 0) || max_side < 1) j.cut_bottom = pick(max_bottom);
    else j.cut_right = pick(max_side);  // on a mirrored copy: the person's other side
    jobs->push_back(j);
  }
}

std::vector<int> frame_cut_rows(const std::vector<Box>& objects, WindowShape shape, std::uint64_t seed) {
  std::vector<int> rows(objects.size(), 0);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const Box& o = objects[i];
    if (!(o.w > 0 && o.h > 0)) continue;
    const double height = shape == WindowShape::kHalfBody ? o.h / kHalfBodyObjectPerPerson
                                                          : o.w / kUpperBodySidePerHeight;
    std::mt19937_64 rng(seed * 0xA24BAED4963EE407ull + i);
    const double c = kFrameCutLow + kFrameCutSpan * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    rows[i] = static_cast<int>(std::ceil(o.y + c * height));
  }
  return rows;
}

bool random_negative_jobs(const std::vector<std::string>& paths, int image_offset, int count, std::uint64_t seed,
                          const WindowGeometry& g, std::vector<WindowJob>* jobs, std::string* error,
                          const WindowFilter& accept) {
  const std::size_t n = paths.size();
  for (std::size_t i = 0; i < n; ++i) {
    int w, h;
    if (!image_size(paths[i], &w, &h, error)) return false;
    if (w < g.padded_w || h < g.padded_h) {
      char buf[512];
      std::snprintf(buf, sizeof buf, "negative image %s (%dx%d) is smaller than the %dx%d px model window",
                    paths[i].c_str(), w, h, g.padded_w, g.padded_h);
      *error = buf;
      return false;
    }
    const int share = static_cast<int>(count / n + (i < count % n ? 1 : 0));
    std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + i);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double max_object_h = std::min(static_cast<double>(w) / g.padded_w, static_cast<double>(h) / g.padded_h) *
                                g.object_h;
    for (int k = 0; k < share; ++k) {
      for (int draw = 0; draw < (accept ? kMaxDrawsPerWindow : 1); ++draw) {
        const double oh = g.object_h * std::exp(u(rng) * std::log(max_object_h / g.object_h));
        const double ow = g.object_w == g.object_h ? oh : oh * g.object_w / g.object_h;
        const double pw = ow * g.padded_w / g.object_w, ph = oh * g.padded_h / g.object_h;
        const double cx = pw / 2 + u(rng) * (w - pw), cy = ph / 2 + u(rng) * (h - ph);
        const Box ob{static_cast<float>(cx - ow / 2), static_cast<float>(cy - oh / 2), static_cast<float>(ow),
                     static_cast<float>(oh)};
        if (accept && !accept(i, padded_window(ob, g))) continue;
        jobs->push_back(WindowJob{image_offset + static_cast<int>(i), ob, 0.0, false});
        break;
      }
    }
  }
  return true;
}

}  // namespace ubd::train
