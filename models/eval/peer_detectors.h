// The peer detectors of the evaluation, all from OpenCV 4.6: the Haar upper-body cascade
// (opencv-data), the HOG people detector (Dalal-Triggs, built in) and contrib's DPM person
// model. Each returns its own boxes with a score that orders them (for the MR-FPPI curve the
// detectors run with a permissive threshold so that the curve reaches high FPPI).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "engine/core/box.h"

namespace ubd::eval {

class PeerDetector {
 public:
  virtual ~PeerDetector() = default;
  virtual const std::string& name() const = 0;
  // True for detectors of whole pedestrians (their boxes get the full-body mapping guess).
  virtual bool full_body() const = 0;
  virtual std::vector<Detection> detect(const cv::Mat& bgr) = 0;
};

// Each factory returns nullptr and sets *error when its model cannot be loaded.
std::unique_ptr<PeerDetector> make_haar_upper_body(const std::string& cascade_xml, std::string* error);
std::unique_ptr<PeerDetector> make_hog_people(std::string* error);
std::unique_ptr<PeerDetector> make_dpm_person(const std::string& model_xml, std::string* error);

constexpr const char* kDefaultHaarUpperBody = "/usr/share/opencv4/haarcascades/haarcascade_upperbody.xml";

}  // namespace ubd::eval
