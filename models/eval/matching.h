// PASCAL matching of detections to ground truth in one image: detections in decreasing score
// order, each takes the still-unmatched ground-truth box it overlaps most, if that
// intersection-over-union exceeds the threshold (0.5); otherwise it is a false positive.
#pragma once

#include <vector>

#include "engine/core/box.h"

namespace ubd::eval {

constexpr double kPascalIou = 0.5;

struct MatchedDetection {
  float score = 0;
  bool true_positive = false;
  int truth = -1;        // index of the matched ground-truth box, -1 for a false positive
  int detection = -1;    // index in the input detection list
  bool ignored = false;  // dropped by an ignore region (ignore_regions.h): neither hit nor FP
};

double intersection_over_union(const Box& a, const Box& b);

// One entry per detection (in decreasing score order; ties keep input order).
std::vector<MatchedDetection> match_detections(const std::vector<Detection>& detections,
                                               const std::vector<Box>& ground_truth, double iou_threshold = kPascalIou);

}  // namespace ubd::eval
