// How well matched detections sit on the ground-truth square, and the per-person matches
// dump (`ubd-offline eval-detect --matches`), for whoever needs detector-like boxes downstream (pose
// training jitter, pose accuracy on detected boxes).
//
// Offsets of a matched detection d against its ground-truth square g (side s):
//   dx = (centre_x(d) - centre_x(g)) / s,  dy = (centre_y(d) - centre_y(g)) / s,
//   log_side = ln(side(d) / s),  side(d) = sqrt(w h) (= w for the squares scored here).
//
// USAGE
//   OffsetStats all = localisation_stats(score.persons);                 // every match
//   OffsetStats op = localisation_stats(score.persons, score.score_at_1_fppi);  // at 1 FPPI
//   write_matches_csv("matches.csv", scores, set, &err);
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "models/eval/annotation.h"
#include "models/eval/evaluation.h"

namespace ubd::eval {

struct Offsets {
  double dx = 0, dy = 0, log_side = 0;
};
Offsets offsets_of(const Box& detection, const Box& truth);

struct OffsetStats {
  int n = 0;
  Offsets mean, sd;  // sd: sample standard deviation (n - 1), 0 when n < 2
};

// Over the found persons whose detection scores at least `min_score`.
OffsetStats localisation_stats(const std::vector<PersonMatch>& persons,
                               float min_score = -std::numeric_limits<float>::infinity());

// Markdown: detector | view | found | dx | dy | ln side ratio, for every match and for the
// matches at the 1-FPPI operating point (mean ± sd).
std::string localisation_table_markdown(const std::vector<DetectorScore>& scores);

// One line per detector, view and annotated person (columns: models/eval/README.md).
bool write_matches_csv(const std::string& path, const std::vector<DetectorScore>& scores,
                       const std::vector<AnnotatedImage>& set, std::string* error);

}  // namespace ubd::eval
