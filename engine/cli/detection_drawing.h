// Draws detections onto a BGR frame: the box, its score, an annotator's label and marks.
#pragma once

#include <vector>

#include "engine/cli/detection_annotation.h"

namespace ubd::cli {

// Only in builds with OpenCV (kHaveVideoAndDrawing). `detections` are those the annotators last
// annotated, in the same order.
void draw_detections(FrameImage& canvas, const std::vector<AnnotatedDetection>& detections,
                     const std::vector<const DetectionAnnotator*>& annotators);

}  // namespace ubd::cli
