// One way for the offline tools to run a detector blob over a set of images with the engine's
// Detector (the runtime code path, one thread): the evaluation (ubd_blob_source.h), the
// bundle's score calibration (`ubd-offline bundle`) and the pose evaluation on detected boxes
// (models/pose/pose_detected.h) all use it.
//
// USAGE
//   DetectorRunner run;
//   if (!run.open_file("ubd_default.ubm", &err) || !run.init_for(frames, limits, &err)) ...
//   std::vector<Detection> found;
//   run.detect(frames[0], DetectOptions(), &found, &err);
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "engine/detect/detector.h"

namespace ubd::eval {

class DetectorRunner {
 public:
  // Headroom added to the largest frame: the pyramid rounds level sizes to multiples of shrink
  // and can round a frame of exactly the maximum size up past it (906 px wide -> 908).
  static constexpr int kSizeHeadroom = 8;

  // The blob from a file, or from bytes (copied to aligned storage: the model is read in place).
  bool open_file(const std::string& path, std::string* error);
  bool open_bytes(const std::vector<std::uint8_t>& bytes, std::string* error);
  const DetectorModel& model() const { return model_; }

  // A detector for frames up to the largest of `frames` plus kSizeHeadroom.
  bool init_for(const std::vector<cv::Mat>& frames, const DetectorLimits& limits, std::string* error);

  // Detections in a BGR frame into *found (cleared first); a frame smaller than the model's
  // window has none. *ms (optional) gets the detection time. False with *error otherwise.
  bool detect(const cv::Mat& bgr, const DetectOptions& options, std::vector<Detection>* found, std::string* error,
              double* ms = nullptr);

 private:
  std::string name_;
  std::vector<std::uint64_t> storage_;
  DetectorModel model_;
  std::vector<std::uint8_t> arena_;
  Detector detector_;
};

}  // namespace ubd::eval
