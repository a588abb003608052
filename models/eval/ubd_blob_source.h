// Runs a ubd detector blob over an annotated set with the engine's Detector (the runtime
// code path, single thread): per-image detections in the set's order and the mean detection
// time per image (decoding excluded). In the robot view each image is cut (robot_view.h)
// before the detector sees it.
#pragma once

#include <string>
#include <vector>

#include "engine/core/box.h"
#include "models/eval/annotation.h"
#include "models/eval/robot_view.h"

namespace ubd::eval {

bool run_blob_over_set(const std::string& blob_path, const std::vector<AnnotatedImage>& set, View view,
                       std::vector<std::vector<Detection>>* per_image, double* ms_per_image, std::string* error);

}  // namespace ubd::eval
