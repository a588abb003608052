// One detector's score on an annotated set in one view, and the tables/plot that put several
// side by side.
//
// USAGE
//   auto truth = upper_body_truth(images);               // squares of DESIGN.md section 6
//   DetectorScore s = score_detector("ubd (d)", per_image, truth, ignore);  // [i] for images[i]
//   s.view = View::kRobot;
//   write_mr_fppi_plot({s, ...}, "Robot view", "mr_fppi_robot.png", &err);
#pragma once

#include <string>
#include <vector>

#include "engine/core/box.h"
#include "models/eval/annotation.h"
#include "models/eval/matching.h"
#include "models/eval/miss_rate.h"
#include "models/eval/robot_view.h"

namespace ubd::eval {

// What happened to one annotated person: the detection PASCAL matching gave it, if any (the
// highest-scored one still free with IoU > 0.5), as scored (after any box mapping).
struct PersonMatch {
  int image = 0, person = 0;  // index in the set, index in that image's persons
  Box truth;                  // its upper-body square
  bool found = false;
  Box box;
  float score = 0;
  double iou = 0;
};

struct DetectorScore {
  std::string name;
  View view = View::kFull;
  std::string mapping;  // how boxes were mapped to upper-body squares ("" = none)
  MissRateCurve curve;  // with ignore regions: the figures targets are stated in
  MissRateCurve curve_no_ignore;
  double lamr = 1, mr_at_0_1 = 1, mr_at_1 = 1;
  double lamr_no_ignore = 1, mr_at_1_no_ignore = 1;
  float score_at_1_fppi = 0;         // operating threshold at 1 FPPI (with ignore regions)
  double ms_per_image = 0;           // 0 = not timed here
  int detections = 0;                // all detections scored
  int ignored = 0;                   // of them, dropped by ignore regions
  std::vector<PersonMatch> persons;  // one per annotated person, set order
};

std::vector<std::vector<Box>> upper_body_truth(const std::vector<AnnotatedImage>& images);

// per_image[i], truth[i] and ignore[i] (ignore regions; may be empty or shorter) belong to
// image i. Matching is done once (a detection matches a person at IoU > iou; PASCAL's 0.5 unless
// asked otherwise, e.g. to see how much of a miss rate is localisation); ignore regions then only
// drop unmatched detections.
DetectorScore score_detector(const std::string& name, const std::vector<std::vector<Detection>>& per_image,
                             const std::vector<std::vector<Box>>& truth,
                             const std::vector<std::vector<Box>>& ignore = {}, double iou = kPascalIou);

// Log-log MR vs FPPI (x 10^-3..10^1, y 0.05..1 as in Dollar's plots) with ignore regions
// applied, LAMR in each label. `scores` are those of one view, drawn and listed in the given
// order: the palette goes by position, so plots of two views with the same order give each
// detector the same colour.
bool write_mr_fppi_plot(const std::vector<DetectorScore>& scores, const std::string& title, const std::string& png_path,
                        std::string* error);

// Markdown, one row per detector name (first-appearance order), LAMR with and without ignore
// regions for each view in `views`.
std::string summary_table_markdown(const std::vector<DetectorScore>& scores, const std::vector<View>& views);

// Markdown for the scores of one view: detector | LAMR | LAMR no ignore | MR@0.1 | MR@1 |
// MR@1 no ignore | ignored | ms/image | box mapping.
std::string view_table_markdown(const std::vector<DetectorScore>& scores, View view);

}  // namespace ubd::eval
