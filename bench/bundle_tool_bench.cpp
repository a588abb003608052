// What a detector bundle costs next to its members alone, in the same run: AcfInria, the
// shipped upper-body model (b), a bundle of (b) alone, the bundle of (b) + AcfInria (mapped
// to the upper-body square) and the shipped default bundle, at 640x480, single thread, on the 30 real frames of
// shared/data/sequences/peds30 (cycled; decoded beforehand, detection only). --model NAME=BLOB
// (repeatable) adds a blob or bundle of one's own, e.g. a candidate default, to the same run.
//   bench/bundle_tool_bench [--frames DIR] [--model NAME=BLOB ...] --benchmark_repetitions=5
//       [--benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true]
// Counters: pyramid_ms and cascade_ms (cascades of every member + NMS) per frame, so the
// second cascade's cost can be read off against the one pyramid both share.
// BM_Threads/<model>/640x480/threads:N: AcfInria and the default bundle with N threads (the
// runtime command's pool, engine/cli/worker_threads.h); wall-clock times, so compare 1 and 2
// threads in one interleaved run:
//   bench/bundle_tool_bench --benchmark_filter=BM_Threads --benchmark_repetitions=9
//       --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bench/bench_main.h"
#include "bench/model_flags.h"
#include "bench/sequence_frames.h"
#include "engine/cli/worker_threads.h"
#include "engine/detect/detector.h"
#include "models/format/bundle_blob.h"

namespace {
namespace fs = std::filesystem;

constexpr int kWidth = 640, kHeight = 480;
const char* const kShipped = UBD_SOURCE_DIR "/models/shipped/";
// AcfInria's box -> upper-body square (models/shipped/ubd_upperbody_b.md) and the calibration
// `ubd-offline bundle --calibrate-neg ../shared/data/negatives` chose for it (no effect on speed).
constexpr float kAcfSide = 0.415f, kAcfTop = 0.003f, kAcfDx = 0.002f, kAcfScale = 0.120744f, kAcfOffset = 0.85598f;

std::vector<std::uint8_t> read_path(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<std::uint8_t> read(const char* name) { return read_path(std::string(kShipped) + name); }

struct LoadedModel {
  std::vector<std::uint64_t> storage;  // aligned copy: blobs are used in place
  ubd::DetectorModel model;
  bool open(const std::vector<std::uint8_t>& bytes) {
    storage.assign(bytes.size() / 8 + 1, 0);
    std::memcpy(storage.data(), bytes.data(), bytes.size());
    return !bytes.empty() && model.open(storage.data(), bytes.size()) == ubd::Status::kOk;
  }
};

void run_detector(benchmark::State& state, const std::shared_ptr<LoadedModel>& m,
                  const std::shared_ptr<std::vector<cv::Mat>>& frames, int threads = 1) {
  ubd::DetectorLimits limits;
  limits.max_workers = threads;
  std::vector<std::uint8_t> arena(ubd::Detector::arena_bytes(m->model, kWidth, kHeight, limits));
  ubd::Detector det;
  if (det.init(m->model, kWidth, kHeight, arena.data(), arena.size(), limits) != ubd::Status::kOk) {
    state.SkipWithError("detector init failed");
    return;
  }
  std::unique_ptr<ubd::WorkerThreads> pool;
  if (threads > 1) {
    pool = std::make_unique<ubd::WorkerThreads>(threads);
    det.set_worker_pool(pool->pool());
  }
  std::size_t i = 0;
  long boxes = 0;
  double pyramid_ms = 0, cascade_ms = 0;
  for (auto _ : state) {
    ubd::Detections out;
    if (!ubd::bench::detect_frame(state, det, *frames, i++, &out)) return;
    boxes += out.count;
    pyramid_ms += det.last_pyramid_ms();
    cascade_ms += det.last_cascade_ms();
    benchmark::DoNotOptimize(out.items);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["boxes/frame"] = benchmark::Counter(static_cast<double>(boxes) / n);
  state.counters["pyramid_ms"] = benchmark::Counter(pyramid_ms / n);
  state.counters["cascade_ms"] = benchmark::Counter(cascade_ms / n);
  state.counters["arena_KB"] = benchmark::Counter(static_cast<double>(arena.size()) / 1024);
}

}  // namespace

int main(int argc, char** argv) {
  ubd::bench::ModelFlags flags;
  if (const int status = ubd::bench::read_model_flags(argc, argv, &flags); status != 0) return status;
  const std::string& frames_dir = flags.frames_dir;
  const std::vector<std::pair<std::string, std::string>>& extra_models = flags.models;
  auto frames = std::make_shared<std::vector<cv::Mat>>(ubd::bench::load_sequence_frames(frames_dir));
  if (frames->empty()) {
    std::fprintf(stderr, "no frames in %s (give --frames DIR): nothing to measure\n", frames_dir.c_str());
    return 0;
  }
  const std::vector<std::uint8_t> acf = read("acfinria.ubm"), ub = read("ubd_upperbody_b.ubm");
  ubd::BundleMemberSpec ub_member, acf_member;
  ub_member.blob = ub;
  acf_member.blob = acf;
  acf_member.side_per_h = kAcfSide, acf_member.top_per_h = kAcfTop, acf_member.dx_per_w = kAcfDx;
  acf_member.score_scale = kAcfScale, acf_member.score_offset = kAcfOffset;
  acf_member.label = "full_body";
  ubd::BundleSpec one, two;
  one.members = {ub_member};
  two.members = {ub_member, acf_member};
  std::string error;
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> models = {
      {"acfinria", acf},
      {"ubd_upperbody_b", ub},
      {"bundle_b", ubd::build_bundle_blob(one, &error)},
      {"bundle_b+acfinria", ubd::build_bundle_blob(two, &error)},
      {"ubd_default", read("ubd_default.ubm")},  // the shipped default of `ubd detect`
      {"ubd_fast", read("ubd_fast.ubm")},
  };
  for (const auto& [name, path] : extra_models) models.emplace_back(name, read_path(path));
  for (const auto& [name, bytes] : models) {
    auto m = std::make_shared<LoadedModel>();
    if (!m->open(bytes)) {
      std::fprintf(stderr, "skipping %s: cannot open the blob %s\n", name.c_str(), error.c_str());
      continue;
    }
    const std::string bench = "BM_Bundle/" + name + "/640x480";
    benchmark::RegisterBenchmark(bench.c_str(), [m, frames](benchmark::State& s) { run_detector(s, m, frames); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    if (name == "acfinria" || name == "ubd_default")
      for (int threads : {1, 2}) {
        const std::string threaded = "BM_Threads/" + name + "/640x480/threads:" + std::to_string(threads);
        benchmark::RegisterBenchmark(threaded.c_str(),
                                     [m, frames, threads](benchmark::State& s) { run_detector(s, m, frames, threads); })
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
      }
  }
  return ubd::bench::run_selected_benchmarks();
}
