#include "models/eval/miss_rate.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ubd::eval {

MissRateCurve miss_rate_curve(std::vector<MatchedDetection> pooled, int ground_truth_count, int image_count) {
  std::stable_sort(pooled.begin(), pooled.end(),
                   [](const MatchedDetection& a, const MatchedDetection& b) { return a.score > b.score; });
  MissRateCurve c;
  c.images = image_count;
  c.ground_truth = ground_truth_count;
  int tp = 0, fp = 0;
  for (const auto& d : pooled) {
    if (d.ignored) continue;
    (d.true_positive ? tp : fp) += 1;
    c.fppi.push_back(image_count > 0 ? static_cast<double>(fp) / image_count : 0.0);
    c.miss_rate.push_back(ground_truth_count > 0 ? 1.0 - static_cast<double>(tp) / ground_truth_count : 0.0);
    c.score.push_back(d.score);
  }
  return c;
}

double miss_rate_at(const MissRateCurve& curve, double fppi) {
  // fppi is non-decreasing: the last point at or below the reference.
  const auto it = std::upper_bound(curve.fppi.begin(), curve.fppi.end(), fppi);
  if (it == curve.fppi.begin()) return 1.0;
  return curve.miss_rate[static_cast<std::size_t>(it - curve.fppi.begin()) - 1];
}

float score_at(const MissRateCurve& curve, double fppi) {
  const auto it = std::upper_bound(curve.fppi.begin(), curve.fppi.end(), fppi);
  if (it == curve.fppi.begin()) return std::numeric_limits<float>::infinity();
  return curve.score[static_cast<std::size_t>(it - curve.fppi.begin()) - 1];
}

std::vector<double> lamr_reference_points() {
  std::vector<double> r;
  for (int i = 0; i <= 8; ++i) r.push_back(std::pow(10.0, -2.0 + 0.25 * i));
  return r;
}

double log_average_miss_rate(const MissRateCurve& curve) {
  double sum = 0;
  const auto refs = lamr_reference_points();
  for (double r : refs) sum += std::log(std::max(miss_rate_at(curve, r), 1e-10));
  return std::exp(sum / static_cast<double>(refs.size()));
}

}  // namespace ubd::eval
