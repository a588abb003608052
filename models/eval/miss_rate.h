// Miss rate against false positives per image (Dollar et al., PAMI 2012) and its summary,
// the log-average miss rate over the nine FPPI points 10^-2, 10^-1.75, ..., 10^0.
//
// The curve has one point per detection (all images pooled, decreasing score): after the
// k-th detection, fppi = false positives so far / images, miss = 1 - true positives / gt.
// The miss rate at a reference FPPI r is the one of the last point with fppi <= r (1 when no
// point qualifies: nothing detected yet). LAMR = exp(mean(log(max(miss, 1e-10)))).
// Detections marked `ignored` (ignore_regions.h) make no point.
#pragma once

#include <vector>

#include "models/eval/matching.h"

namespace ubd::eval {

struct MissRateCurve {
  std::vector<double> fppi;       // non-decreasing
  std::vector<double> miss_rate;  // non-increasing
  std::vector<float> score;       // the score of the detection that made each point
  int images = 0;
  int ground_truth = 0;
};

MissRateCurve miss_rate_curve(std::vector<MatchedDetection> pooled, int ground_truth_count, int image_count);

double miss_rate_at(const MissRateCurve& curve, double fppi);
// Score of that last point (the operating threshold at `fppi`); +infinity when none qualifies.
float score_at(const MissRateCurve& curve, double fppi);

// The nine reference points 10^(-2 + 0.25 i).
std::vector<double> lamr_reference_points();
double log_average_miss_rate(const MissRateCurve& curve);

}  // namespace ubd::eval
