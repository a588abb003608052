// JSON output of `ubd detect`: one record per frame, in a top-level array, written as frames
// are processed (so an interrupted camera run still leaves complete records behind).
//   {"image": "<path>" | <frame index>, "width": W, "height": H, "ms": <detection time>,
//    "detections": [{"x":..,"y":..,"w":..,"h":..,"score":.. [, annotator fields]}]}
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "engine/cli/detection_annotation.h"

namespace ubd::cli {

class DetectionJsonWriter {
 public:
  ~DetectionJsonWriter();
  bool open(const std::string& path, std::string* error);
  // `index_name`: the frame is named by its index (a number, not a string).
  void write_frame(const std::string& name, bool index_name, int width, int height, double ms,
                   const std::vector<AnnotatedDetection>& detections);
  bool close(std::string* error);

 private:
  FILE* file_ = nullptr;
  bool first_ = true;
};

// `s` as a JSON string literal (quotes included, control characters escaped).
std::string json_string(const std::string& s);

}  // namespace ubd::cli
