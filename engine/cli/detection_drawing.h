// Draws detections onto a BGR frame: the box, its score, an annotator's label and marks.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "engine/cli/detection_annotation.h"

namespace ubd::cli {

void draw_detections(cv::Mat& canvas, const std::vector<AnnotatedDetection>& detections,
                     const std::vector<const DetectionAnnotator*>& annotators);

}  // namespace ubd::cli
