#include "models/eval/detector_runner.h"

#include <algorithm>
#include <cstring>

#include "engine/cli/input_file.h"
#include "platform/clock.h"

namespace ubd::eval {

bool DetectorRunner::open_file(const std::string& path, std::string* error) {
  std::vector<std::uint8_t> bytes;
  if (!cli::read_whole_file(path, &bytes, error, "detector blob")) return false;
  if (!open_bytes(bytes, error)) {
    *error = path + ": " + *error;
    return false;
  }
  name_ = path;
  return true;
}

bool DetectorRunner::open_bytes(const std::vector<std::uint8_t>& bytes, std::string* error) {
  storage_.assign(bytes.size() / 8 + 1, 0);
  std::memcpy(storage_.data(), bytes.data(), bytes.size());
  if (model_.open(storage_.data(), bytes.size()) == Status::kOk) return true;
  *error = model_.error();
  return false;
}

bool DetectorRunner::init_for(const std::vector<cv::Mat>& frames, const DetectorLimits& limits, std::string* error) {
  int max_w = 1, max_h = 1;
  for (const cv::Mat& f : frames) max_w = std::max(max_w, f.cols), max_h = std::max(max_h, f.rows);
  max_w += kSizeHeadroom, max_h += kSizeHeadroom;
  arena_.assign(Detector::arena_bytes(model_, max_w, max_h, limits), 0);
  const Status s = arena_.empty() ? Status::kBadImageSize
                                  : detector_.init(model_, max_w, max_h, arena_.data(), arena_.size(), limits);
  if (s == Status::kOk) return true;
  *error = "cannot set up the detector for " + std::to_string(max_w) + "x" + std::to_string(max_h) +
           " images: " + status_message(s);
  return false;
}

bool DetectorRunner::detect(const cv::Mat& bgr, const DetectOptions& options, std::vector<Detection>* found,
                            std::string* error, double* ms) {
  found->clear();
  const ImageView view{bgr.data, bgr.cols, bgr.rows, static_cast<std::ptrdiff_t>(bgr.step[0]), PixelFormat::kBgr8};
  Detections out;
  const double t0 = monotonic_ms();
  const Status s = detector_.detect(view, &out, options);
  if (ms) *ms = monotonic_ms() - t0;
  if (s == Status::kFrameTooSmall) return true;
  if (s != Status::kOk) {
    *error = std::string("detect failed: ") + status_message(s);
    return false;
  }
  found->assign(out.items, out.items + out.count);
  return true;
}

}  // namespace ubd::eval
