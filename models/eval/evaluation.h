// One detector's score on an annotated set, and the table/plot that put several side by side.
//
// USAGE
//   auto truth = upper_body_truth(images);               // squares of DESIGN.md section 6
//   DetectorScore s = score_detector("ubd (d)", per_image, truth);   // per_image[i] for images[i]
//   write_mr_fppi_plot({s, ...}, "mr_fppi.png", &err);
#pragma once

#include <string>
#include <vector>

#include "engine/core/box.h"
#include "models/eval/annotation.h"
#include "models/eval/miss_rate.h"

namespace ubd::eval {

struct DetectorScore {
  std::string name;
  std::string mapping;        // how boxes were mapped to upper-body squares ("" = none)
  MissRateCurve curve;
  double lamr = 1, mr_at_0_1 = 1, mr_at_1 = 1;
  double ms_per_image = 0;    // 0 = not timed here
  int detections = 0;
};

std::vector<std::vector<Box>> upper_body_truth(const std::vector<AnnotatedImage>& images);

DetectorScore score_detector(const std::string& name, const std::vector<std::vector<Detection>>& per_image,
                             const std::vector<std::vector<Box>>& truth);

// Log-log MR vs FPPI (x 10^-3..10^1, y 0.05..1 as in Dollar's plots), LAMR in each label.
bool write_mr_fppi_plot(const std::vector<DetectorScore>& scores, const std::string& title,
                        const std::string& png_path, std::string* error);

// Markdown table: detector | LAMR | MR@0.1 | MR@1 | ms/image | box mapping.
std::string score_table_markdown(const std::vector<DetectorScore>& scores);

}  // namespace ubd::eval
