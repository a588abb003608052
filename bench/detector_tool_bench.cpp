// End-to-end detection speed at 640x480 on ../shared/data/sequences/peds30/ (30 frames),
// single thread: the engine with the imported AcfInria blob on every available ISA, and in
// the same run OpenCV's HOG people detector and Haar upper-body cascade as peers.
// Frames are decoded before timing; one iteration = one frame (cycling through the 30).
// Reported: real time per iteration (ms/frame; FPS = 1000 / that), plus the engine's split
// into pyramid and cascade+NMS. Run:  build/bench/detector_tool_bench --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <cstdio>
#include <sys/stat.h>
#include <cstring>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "engine/detect/detector.h"
#include "platform/file_map.h"
#include "simd/isa.h"

namespace {

const std::string kShared = std::string(UBD_SOURCE_DIR) + "/../shared/data/sequences/peds30/";
const std::string kBlob = std::string(UBD_SOURCE_DIR) + "/models/shipped/acfinria.ubm";
const std::string kHaar = "/usr/share/opencv4/haarcascades/haarcascade_upperbody.xml";

const std::vector<cv::Mat>& frames() {
  static const std::vector<cv::Mat> all = [] {
    std::vector<cv::Mat> v;
    for (int i = 0; i < 1000; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%03d.jpg", i);
      struct stat st {};
      if (stat((kShared + name).c_str(), &st) != 0) break;
      cv::Mat m = cv::imread(kShared + name, cv::IMREAD_COLOR);
      if (m.empty()) break;
      v.push_back(m);
    }
    return v;
  }();
  return all;
}

struct Engine {
  ubd::MappedFile blob;  // the model is used in place, as the engine is meant to
  ubd::DetectorModel model;
  std::vector<std::uint8_t> arena;
  ubd::Detector detector;
  bool ok = false;
  Engine() {
    if (!blob.open(kBlob.c_str()) || model.open(blob.data(), blob.size()) != ubd::Status::kOk) return;
    arena.resize(ubd::Detector::arena_bytes(model, 640, 480));
    ok = detector.init(model, 640, 480, arena.data(), arena.size()) == ubd::Status::kOk;
  }
};

void BM_Detect(benchmark::State& state, ubd::Isa isa) {
  static Engine engine;
  if (!engine.ok) return state.SkipWithError("cannot load models/shipped/acfinria.ubm");
  if (frames().empty()) return state.SkipWithError("../shared/data/sequences/peds30 absent");
  if (!ubd::force_isa(isa)) return state.SkipWithError("ISA not available");
  std::size_t i = 0, detections = 0;
  double pyramid_ms = 0, cascade_ms = 0;
  for (auto _ : state) {
    const cv::Mat& m = frames()[i++ % frames().size()];
    const ubd::ImageView view{m.data, m.cols, m.rows, static_cast<std::ptrdiff_t>(m.step[0]), ubd::PixelFormat::kBgr8};
    ubd::Detections found;
    if (engine.detector.detect(view, &found) != ubd::Status::kOk) return state.SkipWithError("detect failed");
    detections += static_cast<std::size_t>(found.count);
    pyramid_ms += engine.detector.last_pyramid_ms();
    cascade_ms += engine.detector.last_cascade_ms();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["pyramid_ms"] = pyramid_ms / n;
  state.counters["cascade_ms"] = cascade_ms / n;
  state.counters["dets/frame"] = static_cast<double>(detections) / n;
  state.counters["fps"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  ubd::force_isa(ubd::best_isa());
}

void BM_OpenCvHog(benchmark::State& state) {
  if (frames().empty()) return state.SkipWithError("../shared/data/sequences/peds30 absent");
  cv::setNumThreads(1);
  cv::HOGDescriptor hog;
  hog.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector());
  std::size_t i = 0, detections = 0;
  for (auto _ : state) {
    std::vector<cv::Rect> found;
    hog.detectMultiScale(frames()[i++ % frames().size()], found);  // OpenCV defaults: scale 1.05, stride 8
    detections += found.size();
  }
  state.counters["dets/frame"] = static_cast<double>(detections) / static_cast<double>(state.iterations());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_OpenCvHaarUpperBody(benchmark::State& state) {
  if (frames().empty()) return state.SkipWithError("../shared/data/sequences/peds30 absent");
  cv::setNumThreads(1);
  cv::CascadeClassifier haar;
  if (!haar.load(kHaar)) return state.SkipWithError("haarcascade_upperbody.xml not found (opencv-data)");
  std::size_t i = 0, detections = 0;
  cv::Mat grey;
  for (auto _ : state) {
    cv::cvtColor(frames()[i++ % frames().size()], grey, cv::COLOR_BGR2GRAY);
    std::vector<cv::Rect> found;
    haar.detectMultiScale(grey, found);  // OpenCV defaults: scale 1.1, 3 neighbours
    detections += found.size();
  }
  state.counters["dets/frame"] = static_cast<double>(detections) / static_cast<double>(state.iterations());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

const int kRegistered = [] {
  for (ubd::Isa isa : ubd::kAllIsas) {
    if (!ubd::isa_available(isa)) continue;
    benchmark::RegisterBenchmark((std::string("BM_Detect/acfinria/640x480/") + ubd::isa_name(isa)).c_str(), BM_Detect,
                                 isa)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  benchmark::RegisterBenchmark("BM_Peer/OpenCvHog/640x480", BM_OpenCvHog)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("BM_Peer/OpenCvHaarUpperBody/640x480", BM_OpenCvHaarUpperBody)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
