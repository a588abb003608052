// Soft-cascade + NMS alone, per ISA, on the pyramid of tests/golden/test640x480.ppm with the
// shipped AcfInria blob (the pyramid is computed once; Detector::rescan() reruns the cascade).
// This is where the depth-2 kernels of simd/ are compared with their scalar twin.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "engine/detect/detector.h"
#include "simd/isa.h"

namespace {

std::vector<std::uint8_t> read_file(const std::string& path) {
  std::vector<std::uint8_t> out;
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    std::fseek(f, 0, SEEK_END);
    out.resize(static_cast<std::size_t>(std::ftell(f)));
    std::fseek(f, 0, SEEK_SET);
    if (std::fread(out.data(), 1, out.size(), f) != out.size()) out.clear();
    std::fclose(f);
  }
  return out;
}

struct Setup {
  std::vector<std::uint64_t> blob;
  std::vector<std::uint8_t> pixels, arena;
  ubd::DetectorModel model;
  ubd::Detector detector;
  ubd::ImageView frame;
  bool ok = false;
  Setup() {
    const std::vector<std::uint8_t> bytes = read_file(std::string(UBD_SOURCE_DIR) + "/models/shipped/acfinria.ubm");
    const std::vector<std::uint8_t> ppm = read_file(std::string(UBD_SOURCE_DIR) + "/tests/golden/test640x480.ppm");
    const char kHeader[] = "P6\n640 480\n255\n";
    if (bytes.empty() || ppm.size() != 640 * 480 * 3 + sizeof kHeader - 1 ||
        std::memcmp(ppm.data(), kHeader, sizeof kHeader - 1) != 0)
      return;
    blob.resize(bytes.size() / 8 + 1);
    std::memcpy(blob.data(), bytes.data(), bytes.size());
    pixels.assign(ppm.begin() + (sizeof kHeader - 1), ppm.end());
    frame = ubd::ImageView{pixels.data(), 640, 480, 640 * 3, ubd::PixelFormat::kRgb8};
    if (model.open(blob.data(), bytes.size()) != ubd::Status::kOk) return;
    arena.resize(ubd::Detector::arena_bytes(model, 640, 480));
    ubd::Detections d;
    ok = detector.init(model, 640, 480, arena.data(), arena.size()) == ubd::Status::kOk &&
         detector.detect(frame, &d) == ubd::Status::kOk;
  }
};

void BM_Cascade(benchmark::State& state, ubd::Isa isa) {
  static Setup setup;
  if (!setup.ok) return state.SkipWithError("cannot load the blob or tests/golden/test640x480.ppm");
  if (!ubd::force_isa(isa)) return state.SkipWithError("ISA not available");
  ubd::Detections found;
  for (auto _ : state) {
    if (setup.detector.rescan(&found) != ubd::Status::kOk) return state.SkipWithError("rescan failed");
    benchmark::DoNotOptimize(found.count);
  }
  state.counters["detections"] = found.count;
  ubd::force_isa(ubd::best_isa());
}

const int kRegistered = [] {
  for (ubd::Isa isa : ubd::kAllIsas)
    if (ubd::isa_available(isa))
      benchmark::RegisterBenchmark((std::string("BM_Cascade/acfinria/640x480/") + ubd::isa_name(isa)).c_str(),
                                   BM_Cascade, isa)
          ->Unit(benchmark::kMillisecond);
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
