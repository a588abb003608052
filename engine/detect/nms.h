// Non-maximum suppression of detection candidates (DESIGN.md section 4, the toolbox's bbNms
// 'maxg'): sorted by score, a box suppresses every lower-scored box it overlaps by more than
// `overlap`, where overlap = intersection / area of the smaller box (or / union); a box that
// is suppressed suppresses nothing. Optionally a kept box then takes the score-weighted place
// of the boxes it suppressed (NmsParams::vote_iou). In place, no allocation.
#pragma once

#include <cstdint>

#include "engine/core/box.h"
#include "engine/detect/detector_format.h"

namespace ubd {

// Which box of a Detection NMS compares.
enum class NmsBoxes : std::uint8_t {
  kBox,     // Detection::box (a bundle's: mapped to the upper-body square)
  kSource,  // Detection::source, the member's own box (a member's NMS was tuned on those)
};

struct NmsParams {
  detector_blob::NmsType type = detector_blob::NmsType::kGreedyMax;
  detector_blob::NmsOverlap overlap_kind = detector_blob::NmsOverlap::kMin;
  float overlap = 0.65f;
  float score_threshold = -1e30f;  // candidates scoring <= this are dropped first
  // Only boxes of different bundle members suppress each other (agreement fusion: each
  // member's own NMS has already settled its boxes, on its own boxes).
  bool across_members_only = false;
  NmsBoxes boxes = NmsBoxes::kBox;
  // Box voting inside each cluster (0 = off): a kept box becomes the average of itself and the
  // boxes it suppressed that overlap it by IoU >= vote_iou (on the compared boxes), weighted by
  // their scores clipped at 0 (its own weight at least 1e-3). Both Detection::box and ::source
  // move; which boxes are kept and their scores do not change. Why: a detector answers a person
  // with a cloud of windows around the true place and scale, and the single strongest window is a
  // noisier estimate of the place than the cloud's score-weighted centre.
  float vote_iou = 0.f;
};

// A detection plus the position at which the toolbox would have produced it, so ties in
// score are broken exactly as its stable sort does (and identically on every ISA).
struct Candidate {
  Detection detection;
  std::uint64_t order;
};

// Sorts candidates[0, count) by score (descending, ties by order), drops those at or below
// the threshold, suppresses, and compacts the kept ones to the front in score order.
// Returns how many were kept. `suppressed` is caller scratch of at least `count` bytes.
int non_max_suppression(Candidate* candidates, int count, const NmsParams& params, std::uint8_t* suppressed);

// intersection / (smaller area) or / union; 0 when the boxes do not overlap.
double box_overlap(const Box& a, const Box& b, detector_blob::NmsOverlap kind);

}  // namespace ubd
