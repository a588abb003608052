// Frame rate of the shipped upper-body detectors (models/shipped/ubd_upperbody_*.ubm) at
// 640x480, single thread, on the 30 real frames of shared/data/sequences/peds30 (cycled);
// the imported AcfInria pedestrian model runs in the same pass as the reference point.
//   bench/upperbody_tool_bench --benchmark_min_time=2
// Each benchmark reports ms per frame (detection only: frames are decoded beforehand).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bench/bench_main.h"
#include "bench/sequence_frames.h"
#include "engine/detect/detector.h"
#include "platform/file_map.h"

namespace {
namespace fs = std::filesystem;

constexpr int kWidth = 640, kHeight = 480;
const char* const kFrames = UBD_SOURCE_DIR "/../shared/data/sequences/peds30";
const char* const kShipped = UBD_SOURCE_DIR "/models/shipped";

struct LoadedModel {
  ubd::MappedFile file;
  ubd::DetectorModel model;
};

void run_detector(benchmark::State& state, const std::shared_ptr<LoadedModel>& m,
                  const std::shared_ptr<std::vector<cv::Mat>>& frames) {
  std::vector<std::uint8_t> arena(ubd::Detector::arena_bytes(m->model, kWidth, kHeight));
  ubd::Detector det;
  if (det.init(m->model, kWidth, kHeight, arena.data(), arena.size()) != ubd::Status::kOk) {
    state.SkipWithError("detector init failed");
    return;
  }
  std::size_t i = 0;
  long boxes = 0;
  for (auto _ : state) {
    ubd::Detections out;
    if (!ubd::bench::detect_frame(state, det, *frames, i++, &out)) return;
    boxes += out.count;
    benchmark::DoNotOptimize(out.items);
  }
  state.counters["boxes/frame"] = benchmark::Counter(static_cast<double>(boxes) / state.iterations());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

int main(int argc, char** argv) {
  if (!ubd::bench::read_benchmark_flags(&argc, argv)) return 1;
  auto frames = std::make_shared<std::vector<cv::Mat>>(ubd::bench::load_sequence_frames(kFrames));
  if (frames->empty()) {
    std::fprintf(stderr, "no frames in %s: nothing to measure\n", kFrames);
    return 0;
  }
  std::vector<std::string> blobs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(kShipped, ec)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".ubm" && (name.rfind("ubd_upperbody_", 0) == 0 || name == "acfinria.ubm"))
      blobs.push_back(e.path().string());
  }
  std::sort(blobs.begin(), blobs.end());
  for (const auto& path : blobs) {
    auto m = std::make_shared<LoadedModel>();
    if (!m->file.open(path.c_str()) || m->model.open(m->file.data(), m->file.size()) != ubd::Status::kOk) {
      std::fprintf(stderr, "skipping %s: cannot open the blob\n", path.c_str());
      continue;
    }
    const std::string name = "BM_UpperBody/" + fs::path(path).stem().string() + "/640x480";
    benchmark::RegisterBenchmark(name.c_str(), [m, frames](benchmark::State& s) { run_detector(s, m, frames); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  return ubd::bench::run_selected_benchmarks();
}
