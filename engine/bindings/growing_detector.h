// A C API detector for frames up to a size, rebuilt larger when a larger frame arrives (one
// allocation per growth, none per frame), with the detection buffer its limit needs: what the
// Python module and the ROS node both hold.
#pragma once

#include <cstddef>
#include <vector>

#include "engine/capi/ubd.h"

namespace ubd::bindings {

class GrowingDetector {
 public:
  GrowingDetector() = default;
  ~GrowingDetector() { reset(); }
  GrowingDetector(const GrowingDetector&) = delete;
  GrowingDetector& operator=(const GrowingDetector&) = delete;

  // (Re)builds the detector for frames up to w x h; on failure the previous one stays.
  ubd_status fit(const ubd_model* model, const ubd_model* pose_model, int w, int h) {
    ubd_detector* d = nullptr;
    const ubd_status s = ubd_detector_create(model, pose_model, w, h, &d);
    if (s != UBD_OK) return s;
    ubd_detector_destroy(detector_);
    detector_ = d;
    max_width_ = w;
    max_height_ = h;
    found_.resize(static_cast<std::size_t>(ubd_detector_max_detections(d)));
    return UBD_OK;
  }
  bool holds(int w, int h) const { return w <= max_width_ && h <= max_height_; }
  ubd_status detect(const ubd_image& image, int* count) {
    return ubd_detect(detector_, &image, found_.data(), static_cast<int>(found_.size()), count);
  }
  // Ends the detector before the models it uses are closed.
  void reset() {
    ubd_detector_destroy(detector_);
    detector_ = nullptr;
  }

  ubd_detector* get() const { return detector_; }
  const std::vector<ubd_detection>& found() const { return found_; }
  int max_width() const { return max_width_; }
  int max_height() const { return max_height_; }

 private:
  ubd_detector* detector_ = nullptr;
  std::vector<ubd_detection> found_;
  int max_width_ = 0;
  int max_height_ = 0;
};

}  // namespace ubd::bindings
