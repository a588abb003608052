// Pose classification time per upper body, single thread, per ISA, with the shipped model
// (models/shipped/pose.ubm): whole classify() (crop + features + classifier), the
// classifier's products alone (linear model: the 8 x dims product; SRC: the two mat-vec
// products) and, for SRC models, the class-score step under each decision rule at the
// model's shape (the residual rules need W, rank x atoms: random values here, only the time
// matters; they add rank * atoms * 4 bytes to a blob). The blob size is a counter.
//   bench/pose_bench --benchmark_counters_tabular=true
//   UBD_POSE_MODEL=other.ubm bench/pose_bench      (another blob instead of the shipped one)
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "bench/bench_main.h"
#include "engine/pose/pose_classifier.h"
#include "engine/pose/src_scores.h"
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
    // UBD_POSE_MODEL=BLOB times another pose blob (e.g. a colour or residual-rule variant).
    const char* other = std::getenv("UBD_POSE_MODEL");
    const std::string path = other ? std::string(other) : std::string(UBD_SOURCE_DIR) + "/models/shipped/pose.ubm";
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
  if (s.model.linear()) {
    float scores[kPoseClassCount];
    for (auto _ : state) {
      k.matvec(s.model.linear_weights(), kPoseClassCount, p.dims, p.dims, y.data(), scores);
      benchmark::DoNotOptimize(scores);
    }
    state.counters["MFLOP"] = 2e-6 * kPoseClassCount * static_cast<double>(p.dims);
    return;
  }
  for (auto _ : state) {
    k.matvec(s.model.projection(), p.rank, p.dims, p.dims, y.data(), z.data());
    k.matvec(s.model.expansion(), p.atoms, p.rank, p.rank, z.data(), a.data());
    benchmark::DoNotOptimize(a.data());
  }
  state.counters["MFLOP"] = 2e-6 * (static_cast<double>(p.rank) * p.dims + static_cast<double>(p.atoms) * p.rank);
}

void BM_PoseScores(benchmark::State& state, Isa isa, PoseDecision rule) {
  Shipped& s = shipped();
  if (!s.ok) return state.SkipWithError("shipped pose model missing");
  if (!force_isa(isa)) return state.SkipWithError("ISA not available");
  if (s.model.linear()) return state.SkipWithError("linear model: no SRC class-score step");
  const PoseModelParams& p = s.model.params();
  std::mt19937 rng(3);
  std::normal_distribution<float> n;
  std::vector<float> w(static_cast<std::size_t>(p.rank) * p.atoms), a(p.atoms), z(p.rank), work(p.rank);
  for (float& v : w) v = n(rng);
  for (float& v : a) v = n(rng) / 64;
  for (float& v : z) v = n(rng) / 16;
  SrcScoreInputs in;
  in.coeffs = a.data();
  in.reduced = z.data();
  in.subspace_atoms = s.model.subspace_atoms() ? s.model.subspace_atoms() : w.data();
  in.ranges = s.model.class_ranges();
  in.atoms = p.atoms;
  in.rank = p.rank;
  float scores[kPoseClassCount];
  for (auto _ : state) {
    src_class_scores(rule, in, work.data(), scores);
    benchmark::DoNotOptimize(scores);
  }
  state.counters["W_MB"] = pose_decision_needs_atoms(rule) ? 4e-6 * static_cast<double>(w.size()) : 0.0;
  force_isa(best_isa());
}

void register_all() {
  for (Isa isa : kAllIsas) {
    if (!isa_available(isa)) continue;
    benchmark::RegisterBenchmark((std::string("BM_PoseClassify/") + isa_name(isa)).c_str(), BM_PoseClassify, isa)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark((std::string("BM_PoseProjection/") + isa_name(isa)).c_str(), BM_PoseProjection, isa)
        ->Unit(benchmark::kMicrosecond);
    if (shipped().ok && shipped().model.linear()) continue;
    for (std::uint32_t r = 0; r < kPoseDecisionCount; ++r) {
      const PoseDecision rule = static_cast<PoseDecision>(r);
      benchmark::RegisterBenchmark(
          (std::string("BM_PoseScores/") + isa_name(isa) + "/" + pose_decision_name(rule)).c_str(),
          [isa, rule](benchmark::State& st) { BM_PoseScores(st, isa, rule); })
          ->Unit(benchmark::kMicrosecond);
    }
  }
}

}  // namespace

int main(int argc, char** argv) { return ubd::bench::run_benchmarks(argc, argv, register_all); }
