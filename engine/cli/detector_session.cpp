#include "engine/cli/detector_session.h"

#include <algorithm>

#include "platform/clock.h"

namespace ubd::cli {

Status DetectorSession::fit(int width, int height) {
  if (detector_.ready() && width <= max_width_ && height <= max_height_) return Status::kOk;
  int w = std::max(width, max_width_), h = std::max(height, max_height_);
  std::size_t bytes = Detector::arena_bytes(model_, w, h);
  if (bytes == 0 && (w != width || h != height)) {
    // The union of this frame and earlier ones is too large (4100x1000 then 1000x4100):
    // size for this frame alone.
    w = width;
    h = height;
    bytes = Detector::arena_bytes(model_, w, h);
  }
  if (bytes == 0) return Status::kBadConfig;
  arena_.assign(bytes, 0);
  const Status s = detector_.init(model_, w, h, arena_.data(), arena_.size());
  if (s != Status::kOk) return s;
  max_width_ = w;
  max_height_ = h;
  return Status::kOk;
}

Status DetectorSession::detect(const ImageView& frame, Detections* out, double* ms) {
  *ms = 0;
  Status s = validate(frame);
  if (s != Status::kOk) return s;
  if ((s = fit(frame.width, frame.height)) != Status::kOk) return s;
  const double t0 = monotonic_ms();
  s = detector_.detect(frame, out);
  *ms = monotonic_ms() - t0;
  return s;
}

}  // namespace ubd::cli
