#include "models/pose/pose_detected.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>

#include <opencv2/imgcodecs.hpp>

#include "engine/detect/detector.h"
#include "engine/cli/progress.h"
#include "models/eval/matching.h"

namespace ubd::pose {

bool detect_and_match(const std::string& detector_blob, const std::vector<PoseSample>& people, float min_score,
                      std::vector<PoseSample>* out, BoxOffsets* offsets, std::string* error) {
  std::ifstream in(detector_blob, std::ios::binary);
  if (!in) {
    *error = "cannot read detector blob " + detector_blob;
    return false;
  }
  const std::vector<char> blob((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  DetectorModel model;
  if (model.open(blob.data(), blob.size()) != Status::kOk) {
    *error = detector_blob + ": " + model.error();
    return false;
  }
  std::map<std::string, std::vector<std::size_t>> by_image;
  for (std::size_t i = 0; i < people.size(); ++i) by_image[people[i].image].push_back(i);
  *offsets = BoxOffsets{};
  offsets->people = static_cast<int>(people.size());
  std::vector<double> dx, dy, ls;
  Progress progress("detecting", by_image.size());
  for (const auto& [path, members] : by_image) {
    const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
    if (img.empty()) {
      *error = "cannot decode " + path;
      return false;
    }
    std::vector<std::uint8_t> arena(Detector::arena_bytes(model, img.cols, img.rows));
    Detector det;
    Status s = arena.empty() ? Status::kBadImageSize : det.init(model, img.cols, img.rows, arena.data(), arena.size());
    Detections found;
    const ImageView view{img.data, img.cols, img.rows, static_cast<std::ptrdiff_t>(img.step[0]), PixelFormat::kBgr8};
    if (s == Status::kOk) s = det.detect(view, &found);
    if (s != Status::kOk) {
      *error = path + ": detection failed: " + status_message(s);
      return false;
    }
    std::vector<Detection> dets;
    for (int k = 0; k < found.count; ++k) {
      Detection d = found.items[k];
      if (d.score < min_score) continue;
      if (d.box.h > 1.5f * d.box.w) d.box.h = d.box.w;  // pedestrian-shaped: its top square
      dets.push_back(d);
    }
    std::stable_sort(dets.begin(), dets.end(), [](const Detection& a, const Detection& b) { return a.score > b.score; });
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
