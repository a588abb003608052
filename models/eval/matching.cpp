#include "models/eval/matching.h"

#include <algorithm>
#include <numeric>

namespace ubd::eval {

double intersection_over_union(const Box& a, const Box& b) {
  const double iw = std::min(a.x + a.w, b.x + b.w) - std::max(a.x, b.x);
  const double ih = std::min(a.y + a.h, b.y + b.h) - std::max(a.y, b.y);
  if (iw <= 0 || ih <= 0) return 0.0;
  const double inter = iw * ih;
  const double uni = static_cast<double>(a.w) * a.h + static_cast<double>(b.w) * b.h - inter;
  return uni > 0 ? inter / uni : 0.0;
}

std::vector<MatchedDetection> match_detections(const std::vector<Detection>& detections,
                                               const std::vector<Box>& ground_truth, double iou_threshold) {
  std::vector<std::size_t> order(detections.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return detections[a].score > detections[b].score; });
  std::vector<bool> taken(ground_truth.size(), false);
  std::vector<MatchedDetection> out;
  out.reserve(detections.size());
  for (std::size_t i : order) {
    double best = iou_threshold;
    int best_gt = -1;
    for (std::size_t g = 0; g < ground_truth.size(); ++g) {
      if (taken[g]) continue;
      const double o = intersection_over_union(detections[i].box, ground_truth[g]);
      if (o > best) {
        best = o;
        best_gt = static_cast<int>(g);
      }
    }
    if (best_gt >= 0) taken[static_cast<std::size_t>(best_gt)] = true;
    out.push_back(MatchedDetection{detections[i].score, best_gt >= 0, best_gt, static_cast<int>(i)});
  }
  return out;
}

}  // namespace ubd::eval
