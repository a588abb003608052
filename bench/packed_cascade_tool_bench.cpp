// Cascade + NMS alone, per ISA, on the 30 real frames of shared/data/sequences/peds30 (640x480,
// cycled): each member of complete depth-2/3/4 trees on its packed scan ("packed") and on the
// general tree walk ("walk", DetectorLimits::packed_trees = false), in the same run. Per
// iteration the frame's pyramid is computed with the timer paused, then Detector::rescan()
// is timed, so the figure is the cascade's CPU time per frame. Models: the shipped default
// (depth 2) unless --model NAME=BLOB (repeatable) names others, e.g. trainer output of depth 3.
//   bench/packed_cascade_tool_bench [--frames DIR] [--model NAME=BLOB ...] --benchmark_repetitions=5
//       --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bench/bench_main.h"
#include "bench/model_flags.h"
#include "bench/sequence_frames.h"
#include "engine/detect/detector.h"
#include "platform/file_map.h"
#include "simd/isa.h"

namespace {

struct LoadedModel {
  ubd::MappedFile file;  // the blob mapped and used in place, as the engine's callers do
  ubd::DetectorModel model;
  bool open(const std::string& path) {
    return file.open(path.c_str()) && model.open(file.data(), file.size()) == ubd::Status::kOk;
  }
};

void run_cascade(benchmark::State& state, const std::shared_ptr<LoadedModel>& m,
                 const std::shared_ptr<std::vector<cv::Mat>>& frames, bool packed, ubd::Isa isa) {
  ubd::DetectorLimits limits;
  limits.packed_trees = packed;
  std::vector<std::uint8_t> arena(
      ubd::Detector::arena_bytes(m->model, ubd::bench::kSequenceW, ubd::bench::kSequenceH, limits));
  ubd::Detector det;
  if (det.init(m->model, ubd::bench::kSequenceW, ubd::bench::kSequenceH, arena.data(), arena.size(), limits) !=
      ubd::Status::kOk)
    return state.SkipWithError("detector init failed");
  if (!ubd::force_isa(isa)) return state.SkipWithError("ISA not available");
  std::size_t i = 0;
  long boxes = 0;
  for (auto _ : state) {
    state.PauseTiming();
    ubd::Detections out;
    const bool ok = ubd::bench::detect_frame(state, det, *frames, i++, &out);
    state.ResumeTiming();
    if (!ok) break;
    if (det.rescan(&out) != ubd::Status::kOk) {
      state.SkipWithError("rescan failed");
      break;
    }
    boxes += out.count;
    benchmark::DoNotOptimize(out.items);
  }
  ubd::force_isa(ubd::best_isa());
  state.counters["boxes/frame"] = benchmark::Counter(static_cast<double>(boxes) /
                                                     static_cast<double>(state.iterations()));
}

}  // namespace

int main(int argc, char** argv) {
  ubd::bench::ModelFlags flags;
  if (const int status = ubd::bench::read_model_flags(argc, argv, &flags); status != 0) return status;
  const std::string& frames_dir = flags.frames_dir;
  std::vector<std::pair<std::string, std::string>>& models = flags.models;
  auto frames = std::make_shared<std::vector<cv::Mat>>(ubd::bench::load_sequence_frames(frames_dir));
  if (frames->empty()) {
    std::fprintf(stderr, "no frames in %s (give --frames DIR): nothing to measure\n", frames_dir.c_str());
    return 0;
  }
  if (models.empty()) models.emplace_back("ubd_default", UBD_SOURCE_DIR "/models/shipped/ubd_default.ubm");
  for (const auto& [name, path] : models) {
    auto m = std::make_shared<LoadedModel>();
    if (!m->open(path)) {
      std::fprintf(stderr, "skipping %s: cannot open %s\n", name.c_str(), path.c_str());
      continue;
    }
    for (bool packed : {true, false})
      for (ubd::Isa isa : ubd::kAllIsas) {
        if (!ubd::isa_available(isa)) continue;
        const std::string bench = "BM_Cascade/" + name + "/" + (packed ? "packed" : "walk") + "/640x480/" +
                                  ubd::isa_name(isa);
        benchmark::RegisterBenchmark(bench.c_str(), [m, frames, packed, isa](benchmark::State& s) {
          run_cascade(s, m, frames, packed, isa);
        })->Unit(benchmark::kMillisecond);
      }
  }
  return ubd::bench::run_selected_benchmarks();
}
