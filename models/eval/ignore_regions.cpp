#include "models/eval/ignore_regions.h"

#include <algorithm>

#include "models/eval/image_box_csv.h"

namespace ubd::eval {

bool read_ignore_regions(const std::string& path, IgnoreRegionsByImage* out, std::string* error) {
  out->clear();
  return read_image_box_csv(
      path, "ignore regions file", "image,x,y,w,h,kind", 4,
      [&path, out](const std::string& image, const float* v, int line, std::string* error) {
        const Box b{v[0], v[1], v[2], v[3]};
        if (b.w <= 0 || b.h <= 0) {
          *error = path + ":" + std::to_string(line) + ": empty ignore region";
          return false;
        }
        (*out)[image].push_back(b);
        return true;
      },
      error);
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
