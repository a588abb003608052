// JSON output of `ubd detect`: one record per frame, in a top-level array, written as frames
// are processed into a temporary file that replaces the destination when the run ends (an earlier
// file of that name stays intact until then; see output_file.h):
//   {"image": "<path>" | <frame index>, "width": W, "height": H, "ms": <detection time>,
//    "detections": [{"x":..,"y":..,"w":..,"h":..,"score":.. [, annotator fields]}]}
// An input or frame that failed gets {"image": .., "error": "<why>"}; an interrupted run ends
// with {"interrupted": "SIGINT"} and is still a valid JSON array.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "engine/cli/detection_annotation.h"
#include "engine/cli/output_file.h"

namespace ubd::cli {

class DetectionJsonWriter {
 public:
  bool open(const std::string& path, std::string* error);
  // `index_name`: the frame is named by its index (a number, not a string).
  // false when the write failed (disk full); the writer then stays failed.
  bool write_frame(const std::string& name, bool index_name, int width, int height, double ms,
                   const std::vector<AnnotatedDetection>& detections, const std::string& extra_fields = "");
  bool write_error(const std::string& name, bool index_name, const std::string& message);
  // Closes the array (with the interruption record when `interrupted_by` is not null) and
  // renames the file into place; false with `error` when anything failed.
  bool close(std::string* error, const char* interrupted_by = nullptr);
  bool is_open() const { return out_.is_open(); }
  const std::string& error() const { return error_; }

 private:
  bool put(const std::string& text);

  OutputFile out_;
  bool first_ = true;
  bool failed_ = false;
  std::string error_;
};

// `s` as a JSON string literal (quotes included, control characters escaped).
std::string json_string(const std::string& s);

}  // namespace ubd::cli
