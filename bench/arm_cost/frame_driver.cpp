// One 640x480 frame of the engine between marker calls, for bench/arm_cost.py: the static
// ARM cost estimate runs it under qemu-aarch64 (basic-block execution counts between the
// markers, each block costed by llvm-mca) and natively with the kernel-output counters of
// count_outputs.cpp. Phases, each preceded by a warm-up run outside the markers:
//   1 Pyramid::compute (AcfInria's channels and pyramid)
//   2 Detector::detect with AcfInria (pyramid + cascade + NMS)
//   3 Detector::detect with ubd_upperbody_d (grey, LBP) and one PoseClassifier::classify
//     (the kernels AcfInria does not run)
// Usage: frame_driver SOURCE_DIR ISA ARITHMETIC  (ISA: neon, scalar, ...; reference|portable)
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "bench/bench_frame.h"
#include "engine/channels/pyramid.h"
#include "engine/detect/detector.h"
#include "engine/pose/pose_classifier.h"
#include "engine/pose/pose_model.h"
#include "simd/arithmetic.h"
#include "simd/isa.h"

// The markers: their own functions (never inlined), so their first instruction starts a
// translation block that the log reader finds by symbol.
extern "C" __attribute__((noinline)) void arm_cost_phase_begin(int phase) { asm volatile("" ::"r"(phase) : "memory"); }
extern "C" __attribute__((noinline)) void arm_cost_phase_end(int phase) { asm volatile("" ::"r"(phase) : "memory"); }
// Defined by count_outputs.cpp in the native counting build (weak: absent under qemu).
extern "C" void arm_cost_count_phase(int phase) __attribute__((weak));
extern "C" void arm_cost_print_counts() __attribute__((weak));

namespace {

std::vector<std::uint64_t> read_blob(const std::string& path) {
  std::vector<std::uint64_t> out;
  FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return out;
  std::fseek(f, 0, SEEK_END);
  const long n = std::ftell(f);
  std::fseek(f, 0, SEEK_SET);
  out.assign(static_cast<std::size_t>(n) / 8 + 1, 0);
  if (std::fread(out.data(), 1, static_cast<std::size_t>(n), f) != static_cast<std::size_t>(n)) out.clear();
  std::fclose(f);
  out.push_back(static_cast<std::uint64_t>(n));  // the size, last
  return out;
}

void phase(int p) {
  if (arm_cost_count_phase != nullptr) arm_cost_count_phase(p);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ubd;
  if (argc != 4) {
    std::fprintf(stderr, "usage: frame_driver SOURCE_DIR ISA reference|portable\n");
    return 2;
  }
  const std::string dir = argv[1];
  Isa isa;
  Arithmetic arith;
  if (!parse_isa(argv[2], &isa) || !force_isa(isa) || !parse_arithmetic(argv[3], &arith)) {
    std::fprintf(stderr, "bad ISA or arithmetic\n");
    return 2;
  }
  const std::vector<std::uint8_t>& rgb = bench::frame_rgb();
  const ImageView frame{rgb.data(), bench::kFrameW, bench::kFrameH, bench::kFrameW * 3, PixelFormat::kRgb8};

  std::vector<std::uint64_t> acf = read_blob(dir + "/models/shipped/acfinria.ubm");
  std::vector<std::uint64_t> ub = read_blob(dir + "/models/shipped/ubd_upperbody_d.ubm");
  std::vector<std::uint64_t> pose_blob = read_blob(dir + "/models/shipped/pose.ubm");
  if (acf.empty() || ub.empty() || pose_blob.empty()) {
    std::fprintf(stderr, "cannot read the shipped models under %s\n", dir.c_str());
    return 1;
  }
  DetectorModel acf_model, ub_model;
  PoseModel pose_model;
  if (acf_model.open(acf.data(), acf.back()) != Status::kOk || ub_model.open(ub.data(), ub.back()) != Status::kOk ||
      pose_model.open(pose_blob.data(), pose_blob.back()) != Status::kOk) {
    std::fprintf(stderr, "bad shipped model\n");
    return 1;
  }
  acf_model.set_arithmetic(arith);
  ub_model.set_arithmetic(arith);

  // 1: the pyramid alone.
  Pyramid pyr;
  std::vector<std::uint8_t> pyr_arena(
      Pyramid::arena_bytes(acf_model.channel_config(), acf_model.pyramid_config(), frame.width, frame.height));
  Arena arena(pyr_arena.data(), pyr_arena.size());
  if (pyr.init(acf_model.channel_config(), acf_model.pyramid_config(), frame.width, frame.height, arena) != Status::kOk)
    return 1;
  pyr.compute(frame);
  phase(1);
  arm_cost_phase_begin(1);
  pyr.compute(frame);
  arm_cost_phase_end(1);
  phase(0);

  // 2: detection with AcfInria.
  Detector det;
  std::vector<std::uint8_t> det_arena(Detector::arena_bytes(acf_model, frame.width, frame.height));
  if (det.init(acf_model, frame.width, frame.height, det_arena.data(), det_arena.size()) != Status::kOk) return 1;
  Detections found;
  det.detect(frame, &found);
  phase(2);
  arm_cost_phase_begin(2);
  det.detect(frame, &found);
  arm_cost_phase_end(2);
  phase(0);
  const int acf_found = found.count;

  // 3: an upper-body model with grey and LBP channels, and one pose classification.
  Detector ub_det;
  std::vector<std::uint8_t> ub_arena(Detector::arena_bytes(ub_model, frame.width, frame.height));
  if (ub_det.init(ub_model, frame.width, frame.height, ub_arena.data(), ub_arena.size()) != Status::kOk) return 1;
  PoseClassifier pose;
  std::vector<std::uint8_t> pose_arena(PoseClassifier::arena_bytes(pose_model));
  Arena pa(pose_arena.data(), pose_arena.size());
  if (pose.init(pose_model, pa) != Status::kOk) return 1;
  const Box person{250, 100, 120, 120};
  PoseResult pr;
  ub_det.detect(frame, &found);
  pose.classify(frame, person, &pr);
  phase(3);
  arm_cost_phase_begin(3);
  ub_det.detect(frame, &found);
  pose.classify(frame, person, &pr);
  arm_cost_phase_end(3);
  phase(0);

  std::printf("acfinria detections %d, upper-body d detections %d, pose class %d\n", acf_found, found.count,
              static_cast<int>(pr.label));
  if (arm_cost_print_counts != nullptr) arm_cost_print_counts();
  return 0;
}
