// Soft-cascade + NMS alone, per ISA, on the pyramid of tests/golden/test640x480.ppm with the
// shipped AcfInria blob (the pyramid is computed once; Detector::rescan() reruns the cascade).
// This is where the depth-2 kernels of simd/ are compared with their scalar twin.
#include <benchmark/benchmark.h>

#include <cstring>
#include <string>
#include <vector>

#include "engine/detect/detector.h"
#include "platform/file_map.h"
#include "simd/isa.h"

namespace {

struct Setup {
  ubd::MappedFile blob, ppm;  // the model is used in place, as the engine is meant to
  std::vector<std::uint8_t> arena;
  ubd::DetectorModel model;
  ubd::Detector detector;
  ubd::ImageView frame;
  bool ok = false;
  Setup() {
    const char kHeader[] = "P6\n640 480\n255\n";
    const std::size_t header = sizeof kHeader - 1;
    if (!blob.open(UBD_SOURCE_DIR "/models/shipped/acfinria.ubm") ||
        !ppm.open(UBD_SOURCE_DIR "/tests/golden/test640x480.ppm") || ppm.size() != 640 * 480 * 3 + header ||
        std::memcmp(ppm.data(), kHeader, header) != 0)
      return;
    frame = ubd::ImageView{ppm.data() + header, 640, 480, 640 * 3, ubd::PixelFormat::kRgb8};
    if (model.open(blob.data(), blob.size()) != ubd::Status::kOk) return;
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
