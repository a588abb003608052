// Pose classification time per upper body, single thread, per ISA, with the shipped model
// (models/shipped/pose.ubm): whole classify() (crop + features + SRC projection) and the
// two SRC mat-vec products alone. The blob size is reported as a counter.
//   bench/pose_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "engine/pose/pose_classifier.h"
#include "platform/arena.h"
#include "platform/file_map.h"
#include "simd/isa.h"
#include "simd/linalg_kernels.h"

namespace {

using namespace ubd;

struct Shipped {
  MappedFile file;
  PoseModel model;
  bool ok = false;
  Shipped() {
    const std::string path = std::string(UBD_SOURCE_DIR) + "/models/shipped/pose.ubm";
    ok = file.open(path.c_str()) && model.open(file.data(), file.size()) == Status::kOk;
    if (!ok) std::fprintf(stderr, "pose_bench: cannot load %s\n", path.c_str());
  }
};
Shipped& shipped() {
  static Shipped s;
  return s;
}

// A 640x480 frame of smooth noise with a person-sized box in the middle.
std::vector<std::uint8_t> test_frame() {
  std::vector<std::uint8_t> px(640 * 480 * 3);
  std::mt19937 rng(1);
  for (std::size_t i = 0; i < px.size(); ++i) px[i] = static_cast<std::uint8_t>((i / 3 % 640) / 3 + (rng() & 63));
  return px;
}

void BM_PoseClassify(benchmark::State& state, Isa isa) {
  Shipped& s = shipped();
  if (!s.ok) return state.SkipWithError("shipped pose model missing");
  if (!force_isa(isa)) return state.SkipWithError("ISA not available");
  std::vector<std::uint8_t> buf(PoseClassifier::arena_bytes(s.model));
  Arena arena(buf.data(), buf.size());
  PoseClassifier pose;
  if (pose.init(s.model, arena) != Status::kOk) return state.SkipWithError("init failed");
  const std::vector<std::uint8_t> px = test_frame();
  const ImageView frame{px.data(), 640, 480, 640 * 3, PixelFormat::kBgr8};
  const Box box{280.0f, 150.0f, 82.0f, 82.0f};
  PoseResult r;
  for (auto _ : state) {
    pose.classify(frame, box, &r);
    benchmark::DoNotOptimize(r);
  }
  state.counters["blob_MB"] = static_cast<double>(s.file.size()) / 1e6;
  state.counters["arena_KB"] = static_cast<double>(buf.size()) / 1e3;
  // Time per iteration = time per person (one classify() call); see the CPU column under load.
  force_isa(best_isa());
}

void BM_PoseProjection(benchmark::State& state, Isa isa) {
  Shipped& s = shipped();
  if (!s.ok) return state.SkipWithError("shipped pose model missing");
  if (!isa_available(isa)) return state.SkipWithError("ISA not available");
  const LinalgKernels& k = linalg_kernels_for(isa);
  const PoseModelParams& p = s.model.params();
  std::vector<float> y(p.dims, 1.0f / 64), z(p.rank), a(p.atoms);
  for (auto _ : state) {
    k.matvec(s.model.projection(), p.rank, p.dims, p.dims, y.data(), z.data());
    k.matvec(s.model.expansion(), p.atoms, p.rank, p.rank, z.data(), a.data());
    benchmark::DoNotOptimize(a.data());
  }
  state.counters["MFLOP"] = 2e-6 * (static_cast<double>(p.rank) * p.dims + static_cast<double>(p.atoms) * p.rank);
}

void register_all() {
  for (Isa isa : {Isa::Scalar, Isa::Sse41, Isa::Avx2, Isa::Neon}) {
    if (!isa_available(isa)) continue;
    benchmark::RegisterBenchmark((std::string("BM_PoseClassify/") + isa_name(isa)).c_str(), BM_PoseClassify, isa)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark((std::string("BM_PoseProjection/") + isa_name(isa)).c_str(), BM_PoseProjection, isa)
        ->Unit(benchmark::kMicrosecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
