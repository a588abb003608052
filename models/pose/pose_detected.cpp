#include "models/pose/pose_detected.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <opencv2/imgcodecs.hpp>

#include "engine/cli/progress.h"
#include "engine/core/upper_body.h"
#include "models/eval/detector_runner.h"
#include "models/eval/matching.h"

namespace ubd::pose {

bool detect_and_match(const std::string& detector_blob, const std::vector<PoseSample>& people, float min_score,
                      std::vector<PoseSample>* out, BoxOffsets* offsets, std::string* error) {
  eval::DetectorRunner runner;
  if (!runner.open_file(detector_blob, error)) return false;
  std::map<std::string, std::vector<std::size_t>> by_image;
  for (std::size_t i = 0; i < people.size(); ++i) by_image[people[i].image].push_back(i);
  *offsets = BoxOffsets{};
  offsets->people = static_cast<int>(people.size());
  std::vector<double> dx, dy, ls;
  std::vector<Detection> found, dets;
  Progress progress("detecting", by_image.size());
  for (const auto& [path, members] : by_image) {
    // One image at a time (test sets can be large), the detector sized for it.
    const std::vector<cv::Mat> image{cv::imread(path, cv::IMREAD_COLOR)};
    if (image[0].empty()) {
      *error = "cannot decode " + path;
      return false;
    }
    if (!runner.init_for(image, DetectorLimits(), error) || !runner.detect(image[0], DetectOptions(), &found, error)) {
      *error = path + ": " + *error;
      return false;
    }
    dets.clear();
    for (Detection d : found) {
      if (d.score < min_score) continue;
      d.box = pose_square(d.box);  // what `ubd detect` classifies
      dets.push_back(d);
    }
    std::stable_sort(dets.begin(), dets.end(),
                     [](const Detection& a, const Detection& b) { return a.score > b.score; });
    std::vector<bool> taken(members.size(), false);
    for (const Detection& d : dets) {
      int best = -1;
      double best_iou = eval::kPascalIou;
      for (std::size_t m = 0; m < members.size(); ++m) {
        if (taken[m]) continue;
        const double iou = eval::intersection_over_union(d.box, people[members[m]].box);
        if (iou > best_iou) best_iou = iou, best = static_cast<int>(m);
      }
      if (best < 0) continue;
      taken[best] = true;
      const PoseSample& p = people[members[best]];
      PoseSample q = p;
      q.box = d.box;
      out->push_back(q);
      const double side = p.box.w;
      dx.push_back((d.box.x + d.box.w / 2 - (p.box.x + p.box.w / 2)) / side);
      dy.push_back((d.box.y + d.box.h / 2 - (p.box.y + p.box.h / 2)) / side);
      ls.push_back(std::log(d.box.w / side));
    }
    progress.tick();
  }
  progress.done();
  auto stats = [](const std::vector<double>& v, double* mean, double* sd) {
    if (v.empty()) return;
    double s = 0, q = 0;
    for (double x : v) s += x;
    *mean = s / v.size();
    for (double x : v) q += (x - *mean) * (x - *mean);
    *sd = v.size() > 1 ? std::sqrt(q / (v.size() - 1)) : 0;
  };
  offsets->matched = static_cast<int>(dx.size());
  stats(dx, &offsets->mean_dx, &offsets->sd_dx);
  stats(dy, &offsets->mean_dy, &offsets->sd_dy);
  stats(ls, &offsets->mean_log_scale, &offsets->sd_log_scale);
  return true;
}

}  // namespace ubd::pose
