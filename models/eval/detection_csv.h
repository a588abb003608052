// Per-image detection lists on disk: CSV lines "image,x,y,w,h,score" (the format of
// tests/golden/pennfudan_dev/acfinria_detections.csv; image = file base name, boxes 0-based
// continuous). Used to cache slow peers and to evaluate detections computed elsewhere.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/core/box.h"

namespace ubd::eval {

using DetectionsByImage = std::map<std::string, std::vector<Detection>>;

// A header line (first field not followed by numbers) is skipped.
bool read_detection_csv(const std::string& path, DetectionsByImage* out, std::string* error);
bool write_detection_csv(const std::string& path, const DetectionsByImage& d, std::string* error);

}  // namespace ubd::eval
