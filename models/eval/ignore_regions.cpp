#include "models/eval/ignore_regions.h"

#include <algorithm>
#include <cstdio>
#include <fstream>

namespace ubd::eval {

bool read_ignore_regions(const std::string& path, IgnoreRegionsByImage* out, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = "cannot open ignore regions file " + path;
    return false;
  }
  out->clear();
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::size_t comma = line.find(',');
    Box b;
    if (comma == std::string::npos ||
        std::sscanf(line.c_str() + comma + 1, "%f,%f,%f,%f", &b.x, &b.y, &b.w, &b.h) != 4) {
      if (line_no == 1) continue;  // header
      *error = path + ":" + std::to_string(line_no) + ": expected image,x,y,w,h,kind";
      return false;
    }
    if (b.w <= 0 || b.h <= 0) {
      *error = path + ":" + std::to_string(line_no) + ": empty ignore region";
      return false;
    }
    (*out)[line.substr(0, comma)].push_back(b);
  }
  return true;
}

double coverage_by(const Box& d, const Box& region) {
  const double area = static_cast<double>(d.w) * d.h;
  if (area <= 0) return 0.0;
  // In double: a region edge at a fraction of a pixel must not round a coverage across 0.5.
  const double iw = std::min(double(d.x) + d.w, double(region.x) + region.w) - std::max<double>(d.x, region.x);
  const double ih = std::min(double(d.y) + d.h, double(region.y) + region.h) - std::max<double>(d.y, region.y);
  if (iw <= 0 || ih <= 0) return 0.0;
  return iw * ih / area;
}

void mark_ignored(const std::vector<Detection>& detections, const std::vector<Box>& regions,
                  std::vector<MatchedDetection>* matches) {
  for (auto& m : *matches) {
    if (m.true_positive || m.detection < 0) continue;
    const Box& d = detections[static_cast<std::size_t>(m.detection)].box;
    m.ignored = std::any_of(regions.begin(), regions.end(),
                            [&](const Box& r) { return coverage_by(d, r) >= kIgnoreCoverage; });
  }
}

}  // namespace ubd::eval
