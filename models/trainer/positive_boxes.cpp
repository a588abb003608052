#include "models/trainer/positive_boxes.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

namespace ubd::train {
namespace {

// The image exists and the box lies in it to kBoxOverhang of its height.
bool check_box(PositiveBox* box, std::string* why) {
  const cv::Mat m = cv::imread(box->path, cv::IMREAD_UNCHANGED);
  if (m.empty()) return *why = "cannot read image " + box->path, false;
  box->width = m.cols, box->height = m.rows;
  const Box& p = box->person;
  const double slack = kBoxOverhang * p.h;
  if (p.x < -slack || p.y < -slack || p.x + p.w > m.cols + slack || p.y + p.h > m.rows + slack) {
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "box %.1f,%.1f %.1fx%.1f lies outside image %s (%dx%d) by more than %.0f%% of its height", p.x, p.y,
                  p.w, p.h, box->path.c_str(), m.cols, m.rows, 100 * kBoxOverhang);
    *why = buf;
    return false;
  }
  return true;
}

bool inside_crop(const Box& b, const PositiveBox& crop) {
  const double sx = kPartOverhang * b.w, sy = kPartOverhang * b.h;
  return b.x >= -sx && b.y >= -sy && b.x + b.w <= crop.width + sx && b.y + b.h <= crop.height + sy;
}

}  // namespace

bool read_positive_boxes(const std::vector<std::string>& csvs, const std::string& root, int max_boxes,
                         const std::string& flag, std::vector<PositiveBox>* out, std::string* error) {
  for (const std::string& csv : csvs) {
    // The limit is reached: later CSVs are neither opened nor read.
    if (max_boxes > 0 && static_cast<int>(out->size()) >= max_boxes) return true;
    std::ifstream in(csv);
    if (!in) return *error = flag + ": cannot read CSV " + csv, false;
    if (!read_positive_box_csv(in, csv, root, max_boxes, check_box, out, error))
      return *error = flag + " " + *error, false;
  }
  return true;
}

void positive_box_jobs(const std::vector<PositiveBox>& boxes, int image_offset, const std::vector<double>& rotations,
                       bool mirror, WindowShape shape, const WindowGeometry& g, std::vector<WindowJob>* jobs) {
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Box ob = object_box_of_person(shape, g, boxes[i].person);
    for (double a : rotations)
      for (int m = 0; m < (mirror ? 2 : 1); ++m)
        jobs->push_back(WindowJob{image_offset + static_cast<int>(i), ob, a, m == 1});
  }
}

void positive_box_part_jobs(const std::vector<PositiveBox>& boxes, int image_offset, WindowShape shape,
                            const WindowGeometry& g, const PartOptions& parts, std::vector<WindowJob>* jobs) {
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Box& p = boxes[i].person;
    const Box object = object_box_of_person(shape, g, p);
    for (const Box& b : person_part_boxes(shape, g, parts, p, upper_body_of_person(p), object))
      if (inside_crop(b, boxes[i])) jobs->push_back(WindowJob{image_offset + static_cast<int>(i), b, 0.0, false});
  }
}

}  // namespace ubd::train
