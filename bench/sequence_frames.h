// The real frames the end-to-end benchmarks cycle through: every .jpg of a folder (by name),
// decoded beforehand and brought to 640x480, so that decoding is never timed; one detection on
// one of them.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/detect/detector.h"

namespace ubd::bench {

constexpr int kSequenceW = 640, kSequenceH = 480;

// shared/data/sequences/peds30 beside the checkout.
inline std::string peds30_dir() { return UBD_SOURCE_DIR "/../shared/data/sequences/peds30"; }

// Empty when the folder is missing or holds no decodable .jpg.
inline std::vector<cv::Mat> load_sequence_frames(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".jpg") names.push_back(e.path().string());
  std::sort(names.begin(), names.end());
  std::vector<cv::Mat> frames;
  for (const auto& n : names) {
    cv::Mat m = cv::imread(n, cv::IMREAD_COLOR);
    if (m.empty()) continue;
    if (m.cols != kSequenceW || m.rows != kSequenceH)
      cv::resize(m, m, cv::Size(kSequenceW, kSequenceH), 0, 0, cv::INTER_AREA);
    frames.push_back(m);
  }
  return frames;
}

// Detects on frame `i` of the cycle (wrapping round); false, with the benchmark marked failed,
// when the detector refuses it.
inline bool detect_frame(benchmark::State& state, Detector& det, const std::vector<cv::Mat>& frames, std::size_t i,
                         Detections* out) {
  const cv::Mat& f = frames[i % frames.size()];
  const ImageView v{f.data, f.cols, f.rows, static_cast<std::ptrdiff_t>(f.step[0]), PixelFormat::kBgr8};
  if (det.detect(v, out) == Status::kOk) return true;
  state.SkipWithError("detect failed");
  return false;
}

}  // namespace ubd::bench
