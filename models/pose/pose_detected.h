// Pose on the detector's boxes: run a detector blob over the test images, match its detections
// to the test people's upper-body squares (PASCAL: detections by decreasing score, each takes the
// unmatched square it overlaps most if IoU > 0.5) and return one sample per matched person with
// the detection's box (its top w x w square when it is pedestrian-shaped, as `ubd detect` does)
// and the person's label. Also measures how the matched boxes sit on the annotated squares.
#pragma once

#include <string>
#include <vector>

#include "models/pose/pose_samples.h"

namespace ubd::pose {

struct BoxOffsets {
  int matched = 0, people = 0;  // matched people of `people` labelled ones
  // Per matched person, relative to the annotated square of side s: centre offsets dx, dy in
  // units of s, and log(side_detected / s). Means and standard deviations.
  double mean_dx = 0, mean_dy = 0, mean_log_scale = 0;
  double sd_dx = 0, sd_dy = 0, sd_log_scale = 0;
};

// `people`: the test samples (originals). Appends the matched samples (same label, group and
// image, the detection's square as box) to *out. min_score: detections below it are dropped.
bool detect_and_match(const std::string& detector_blob, const std::vector<PoseSample>& people, float min_score,
                      std::vector<PoseSample>* out, BoxOffsets* offsets, std::string* error);

}  // namespace ubd::pose
