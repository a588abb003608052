#include "models/trainer/positive_boxes.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

namespace ubd::train {
namespace {

std::string where(const std::string& csv, int line) { return csv + ":" + std::to_string(line); }

bool parse_number(const std::string& field, float* out) {
  const char* s = field.c_str();
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  while (end && (*end == ' ' || *end == '\t' || *end == '\r')) ++end;
  if (end == s || *end != '\0' || !std::isfinite(v) || std::abs(v) > 1e7) return false;
  *out = static_cast<float>(v);
  return true;
}

std::string trimmed(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// Parses one data line into *box (path and person); false with *why on a malformed line.
bool parse_line(const std::string& line, const std::string& root, PositiveBox* box, std::string* why) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) f.push_back(trimmed(item));
  if (!line.empty() && line.back() == ',') f.push_back("");
  if (f.size() != 5) return *why = "expected 5 fields file,x,y,w,h, got " + std::to_string(f.size()), false;
  if (f[0].empty()) return *why = "empty file name", false;
  float v[4];
  static const char* const kNames[] = {"x", "y", "w", "h"};
  for (int k = 0; k < 4; ++k)
    if (!parse_number(f[static_cast<std::size_t>(k + 1)], &v[k]))
      return *why = std::string(kNames[k]) + " is not a finite number: '" + f[static_cast<std::size_t>(k + 1)] + "'",
             false;
  if (v[2] < 1.f || v[3] < 1.f) return *why = "box width and height must be at least 1 pixel", false;
  box->path = (f[0][0] == '/' || root.empty()) ? f[0] : root + "/" + f[0];
  box->person = Box{v[0], v[1], v[2], v[3]};
  return true;
}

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
                  "box %.1f,%.1f %.1fx%.1f lies outside image %s (%dx%d) by more than %.0f%% of its height",
                  p.x, p.y, p.w, p.h, box->path.c_str(), m.cols, m.rows, 100 * kBoxOverhang);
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
                         std::vector<PositiveBox>* out, std::string* error) {
  for (const std::string& csv : csvs) {
    std::ifstream in(csv);
    if (!in) return *error = "cannot read positive-box CSV " + csv, false;
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      const std::string t = trimmed(line);
      if (t.empty() || t[0] == '#' || (n == 1 && t == "file,x,y,w,h")) continue;
      if (max_boxes > 0 && static_cast<int>(out->size()) >= max_boxes) return true;
      PositiveBox box;
      std::string why;
      if (!parse_line(t, root, &box, &why) || !check_box(&box, &why))
        return *error = "positive boxes " + where(csv, n) + ": " + why, false;
      out->push_back(box);
    }
    if (in.bad()) return *error = "error reading positive-box CSV " + csv, false;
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
