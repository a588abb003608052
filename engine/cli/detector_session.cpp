#include "engine/cli/detector_session.h"

#include <algorithm>
#include <cstdio>
#include <new>

#include "engine/channels/pyramid.h"
#include "platform/clock.h"

namespace ubd::cli {

DetectorSession::DetectorSession(const DetectorModel& model, int threads) : model_(model) {
  limits_.max_workers = std::max(1, std::min(threads, DetectorLimits::kMaxWorkers));
  if (limits_.max_workers > 1) {
    threads_ = std::make_unique<WorkerThreads>(limits_.max_workers);
    detector_.set_worker_pool(threads_->pool());
  }
}

Status DetectorSession::fit(int width, int height) {
  if (detector_.ready() && width <= max_width_ && height <= max_height_) return Status::kOk;
  int w = std::max(width, max_width_), h = std::max(height, max_height_);
  std::size_t bytes = Detector::arena_bytes(model_, w, h, limits_);
  if (bytes == 0 && (w != width || h != height)) {
    // The union of this frame and earlier ones is too large (4100x1000 then 1000x4100):
    // size for this frame alone.
    w = width;
    h = height;
    bytes = Detector::arena_bytes(model_, w, h, limits_);
  }
  if (bytes == 0) {
    // Name the limit: the largest frame of this aspect the model's pyramid supports
    // (Pyramid::kMaxLevels scales, 32-bit feature offsets).
    double lo = 0, hi = 1;
    for (int i = 0; i < 30; ++i) {
      const double mid = (lo + hi) / 2;
      const int mw = static_cast<int>(width * mid), mh = static_cast<int>(height * mid);
      (mw > 0 && mh > 0 && Detector::arena_bytes(model_, mw, mh, limits_) > 0 ? lo : hi) = mid;
    }
    char b[220];
    std::snprintf(b, sizeof b,
                  "a %dx%d frame exceeds what this model's detector supports (about %dx%d at this aspect: at most "
                  "%d pyramid scales); downscale the input",
                  width, height, static_cast<int>(width * lo), static_cast<int>(height * lo),
                  PyramidConfig::kMaxLevels);
    error_ = b;
    return Status::kBadConfig;
  }
  // The old arena goes first so that the new one can take its place.
  std::vector<std::uint8_t>().swap(arena_);
  max_width_ = max_height_ = 0;
  try {
    arena_.assign(bytes, 0);
  } catch (const std::bad_alloc&) {
    char b[160];
    std::snprintf(b, sizeof b, "out of memory: the detector needs %.0f MB for a %dx%d frame",
                  static_cast<double>(bytes) / (1 << 20), w, h);
    error_ = b;
    return Status::kArenaTooSmall;
  }
  const Status s = detector_.init(model_, w, h, arena_.data(), arena_.size(), limits_);
  if (s != Status::kOk) {
    error_ = status_message(s);
    return s;
  }
  max_width_ = w;
  max_height_ = h;
  return Status::kOk;
}

Status DetectorSession::detect(const ImageView& frame, Detections* out, double* ms) {
  *ms = 0;
  error_.clear();
  Status s = validate(frame);
  if (s != Status::kOk) {
    error_ = status_message(s);
    return s;
  }
  if ((s = fit(frame.width, frame.height)) != Status::kOk) return s;
  const double t0 = monotonic_ms();
  s = detector_.detect(frame, out);
  *ms = monotonic_ms() - t0;
  if (s != Status::kOk) error_ = status_message(s);
  return s;
}

}  // namespace ubd::cli
