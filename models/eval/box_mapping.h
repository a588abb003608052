// Fixed mapping from a peer detector's box to the upper-body square (engine/core/upper_body.h),
// so that full-body detectors (HOG, DPM, AcfInria) and other upper-body detectors (Haar) are
// scored against the same ground truth as ours.
//
//   side = side_per_h * h,   top = y + top_per_h * h,   centre x = x + w/2 + dx_per_w * w
//
// fit_box_mapping() fits the three numbers on an annotated set: starting from a guess, every
// detection whose mapped square overlaps a ground-truth square (IoU > 0.3) votes with the
// values that would have mapped it exactly onto that square; the median of the votes is
// taken (robust to the odd wrong match) and the procedure repeated a few times.
#pragma once

#include <string>
#include <vector>

#include "engine/core/box.h"

namespace ubd::eval {

struct BoxMapping {
  double side_per_h = 1.0;
  double top_per_h = 0.0;
  double dx_per_w = 0.0;
  std::string describe() const;  // "side 0.41h, top y+0.00h, cx+0.00w"
};

// Pedestrian box -> upper-body square exactly as the upper-body rule defines it: the starting guess for
// full-body detectors. Upper-body detectors start from the identity (side = h).
BoxMapping full_body_mapping();
BoxMapping identity_mapping();

Box apply_mapping(const BoxMapping& m, const Box& b);
std::vector<Detection> apply_mapping(const BoxMapping& m, const std::vector<Detection>& d);

// detections[i] and truth[i] belong to image i; truth holds upper-body squares.
BoxMapping fit_box_mapping(const std::vector<std::vector<Detection>>& detections,
                           const std::vector<std::vector<Box>>& truth, const BoxMapping& guess, int* votes = nullptr);

}  // namespace ubd::eval
