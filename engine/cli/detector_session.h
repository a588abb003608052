// The engine's Detector as `ubd detect` uses it: sized for the largest frame seen so far.
// The engine never allocates per frame; this front end re-initialises (and allocates once
// more) only when a frame is larger than every earlier one (for this frame alone when the
// largest width and height together exceed what the detector supports).
// With threads > 1 the session owns a thread pool (worker_threads.h) and hands the detector
// its hook: the detections are those of one thread.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/cli/worker_threads.h"
#include "engine/detect/detector.h"

namespace ubd::cli {

class DetectorSession {
 public:
  // threads: 1 .. DetectorLimits::kMaxWorkers (the calling thread counts as one).
  explicit DetectorSession(const DetectorModel& model, int threads = 1);
  // Detects on `frame`; `ms` receives the time of Detector::detect() alone.
  // On failure error() says why in one line (an allocation failure names the bytes and frame).
  Status detect(const ImageView& frame, Detections* out, double* ms);
  const std::string& error() const { return error_; }

 private:
  Status fit(int width, int height);

  const DetectorModel& model_;
  DetectorLimits limits_;
  std::unique_ptr<WorkerThreads> threads_;  // null for one thread
  Detector detector_;
  std::vector<std::uint8_t> arena_;
  int max_width_ = 0;
  int max_height_ = 0;
  std::string error_;
};

}  // namespace ubd::cli
