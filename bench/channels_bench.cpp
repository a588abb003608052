// Channel kernels and the full feature pyramid at 640x480, single thread, once per ISA this
// CPU runs: BM_<Kernel>/640x480/<isa>, BM_Channels/640x480/<isa>, BM_Pyramid/640x480/<isa>.
// Input: tests/golden/test640x480.ppm (a synthetic texture when it cannot be read).
// x86 ISAs also run as <isa>_tables: the rcp/rsqrt emulation's table path, which CPUs whose
// rcpps/rsqrtps differ from the reference take; every ISA as <isa>_portable: the portable
// arithmetic (simd/arithmetic.h), which every CPU runs the same way.
//   channels_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "bench/bench_main.h"
#include "bench/bench_frame.h"
#include "engine/channels/channels.h"
#include "engine/channels/pyramid.h"
#include "simd/channel_kernels.h"
#include "simd/isa.h"
#ifdef UBD_HAVE_AVX2
#include "simd/channels/approx/approx_control_avx2.h"
#endif
#ifdef UBD_HAVE_SSE41
#include "simd/channels/approx/approx_control_sse41.h"
#endif

namespace ubd {
namespace {

constexpr int kW = bench::kFrameW, kH = bench::kFrameH, kShrink = 4;

using bench::frame_rgb;

// Full-resolution planes shared by the kernel benchmarks (computed once with the scalar path).
struct Planes {
  std::size_t plane = static_cast<std::size_t>(kW) * kH;  // first: the vectors' sizes use it
  std::vector<float> luv, gray, mag, ori, smooth, out, scratch;
  std::vector<std::int32_t> acos_index, index_out;  // orientations as acos table indices
  Planes()
      : luv(3 * plane), gray(plane), mag(plane), ori(plane), smooth(plane), out(3 * plane), scratch(plane),
        acos_index(plane), index_out(plane) {
    const ChannelKernels& k = channel_kernels_for(Isa::Scalar);
    k.luv(frame_rgb().data(), kW * 3, PixelLayout{}, kW, kH, &luv[0], &luv[plane], &luv[2 * plane], kW);
    k.gray(frame_rgb().data(), kW * 3, PixelLayout{}, kW, kH, gray.data(), kW);
    const float* p[3] = {&luv[0], &luv[plane], &luv[2 * plane]};
    k.grad_mag(p, 3, kW, kW, kH, mag.data(), ori.data(), kW);
    k.grad_mag_band_acos_index(p, 3, kW, kW, kH, false, false, out.data(), acos_index.data(), kW);
    k.conv_tri(mag.data(), kW, smooth.data(), kW, kW, kH, 5, scratch.data());
  }
};

Planes& planes() {
  static Planes p;
  return p;
}

using KernelBody = void (*)(const ChannelKernels&, Planes&);

void luv_body(const ChannelKernels& k, Planes& p) {
  k.luv(frame_rgb().data(), kW * 3, PixelLayout{}, kW, kH, &p.out[0], &p.out[p.plane], &p.out[2 * p.plane], kW);
}
void gray_body(const ChannelKernels& k, Planes& p) {
  k.gray(frame_rgb().data(), kW * 3, PixelLayout{}, kW, kH, p.out.data(), kW);
}
void conv_tri1_body(const ChannelKernels& k, Planes& p) {
  k.conv_tri(p.luv.data(), kW, p.out.data(), kW, kW, kH, 1, p.scratch.data());
}
void conv_tri5_body(const ChannelKernels& k, Planes& p) {
  k.conv_tri(p.mag.data(), kW, p.out.data(), kW, kW, kH, 5, p.scratch.data());
}
void grad_mag_body(const ChannelKernels& k, Planes& p) {
  const float* src[3] = {&p.luv[0], &p.luv[p.plane], &p.luv[2 * p.plane]};
  k.grad_mag(src, 3, kW, kW, kH, &p.out[0], &p.out[p.plane], kW);
}
// The engine's pair with the orientation as acos indices: magnitude + indices, then the
// histogram looks the angles up (compare with BM_GradMag + BM_GradHist).
void grad_mag_acos_index_body(const ChannelKernels& k, Planes& p) {
  const float* src[3] = {&p.luv[0], &p.luv[p.plane], &p.luv[2 * p.plane]};
  k.grad_mag_band_acos_index(src, 3, kW, kW, kH, false, false, &p.out[0], p.index_out.data(), kW);
}
void grad_mag_norm_body(const ChannelKernels& k, Planes& p) {
  std::copy(p.mag.begin(), p.mag.end(), p.out.begin());  // also timed: one plane copy
  k.grad_mag_norm(p.out.data(), p.smooth.data(), kW, kW, kH, 0.005f);
}
void grad_hist_body(const ChannelKernels& k, Planes& p) {
  const int cells = (kW / kShrink) * (kH / kShrink);
  k.grad_hist(p.mag.data(), p.ori.data(), kW, kW, kH, kShrink, 6, p.out.data(), kW / kShrink, cells);
}
void grad_hist_acos_index_body(const ChannelKernels& k, Planes& p) {
  const int cells = (kW / kShrink) * (kH / kShrink);
  k.grad_hist_acos_index(p.mag.data(), p.acos_index.data(), kW, kW, kH, kShrink, 6, p.out.data(), kW / kShrink, cells);
}
void lbp_body(const ChannelKernels& k, Planes& p) { k.lbp(p.gray.data(), kW, kW, kH, p.out.data(), kW); }
void aggregate_body(const ChannelKernels& k, Planes& p) {
  k.aggregate(p.mag.data(), kW, kW / kShrink, kH / kShrink, kShrink, 1.0f / 16, p.out.data(), kW / kShrink);
}
void resample_body(const ChannelKernels& k, Planes& p) {
  // The octave step of the pyramid: one 640x480 plane to 320x240.
  static std::vector<int> xb(kW / 2 + 1), yb(kH / 2 + 1), xi(resample_axis_capacity(kW, kW / 2)),
      yi(resample_axis_capacity(kH, kH / 2));
  static std::vector<float> xw(xi.size()), yw(yi.size());
  ResampleAxis ax, ay;
  build_resample_axis(kW, kW / 2, xb.data(), xi.data(), xw.data(), &ax);
  build_resample_axis(kH, kH / 2, yb.data(), yi.data(), yw.data(), &ay);
  k.resample(p.luv.data(), kW, p.out.data(), kW / 2, ax, ay, 1.0f, p.scratch.data());
}
void resample_approx_body(const ChannelKernels& k, Planes& p) {
  // An approximated pyramid level: the 10 channels of a 160x120-cell exact level to the
  // next scale down, 2^(-1/8) (147x110), here 10 windows of the magnitude plane.
  constexpr int kSw = 160, kSh = 120, kDw = 147, kDh = 110, kChannels = 10;
  static std::vector<int> xb(kDw + 1), yb(kDh + 1), xi(resample_axis_capacity(kSw, kDw)),
      yi(resample_axis_capacity(kSh, kDh));
  static std::vector<float> xw(xi.size()), yw(yi.size());
  ResampleAxis ax, ay;
  build_resample_axis(kSw, kDw, xb.data(), xi.data(), xw.data(), &ax);
  build_resample_axis(kSh, kDh, yb.data(), yi.data(), yw.data(), &ay);
  for (int c = 0; c < kChannels; ++c)
    k.resample(p.mag.data() + c * 32, kW, p.out.data() + c * kDw * kDh, kDw, ax, ay, 0.95f, p.scratch.data());
}
// Every approximated level of BM_Pyramid (AcfInria, 640x480; counted by logging its
// resample calls): 10 channels each, from the exact levels of 160x120, 80x60 and 40x30 cells.
struct ApproxLevel {
  int sw, sh, dw, dh;
};
constexpr ApproxLevel kApproxLevels[] = {
    {160, 120, 147, 110}, {160, 120, 135, 101}, {160, 120, 124, 93}, {160, 120, 113, 85},
    {80, 60, 104, 78},    {80, 60, 95, 71},     {80, 60, 87, 65},    {80, 60, 73, 55},
    {80, 60, 67, 50},     {80, 60, 61, 46},     {80, 60, 56, 42},    {40, 30, 52, 39},
    {40, 30, 48, 36},     {40, 30, 44, 33},     {40, 30, 37, 28},    {40, 30, 33, 25}};
constexpr int kLevelChannels = 10, kMaxLevelLen = 160;

// The axes of one approximated level (built in the timed loop, as the pyramid's per-frame
// work was before it kept them: a small part).
struct LevelAxes {
  std::vector<int> xb, yb, xi, yi;
  std::vector<float> xw, yw;
  ResampleAxis x, y;
  LevelAxes()
      : xb(kMaxLevelLen + 1), yb(kMaxLevelLen + 1), xi(resample_axis_capacity(kMaxLevelLen, kMaxLevelLen)),
        yi(xi.size()), xw(xi.size()), yw(xi.size()) {}
  void build(const ApproxLevel& l) {
    build_resample_axis(l.sw, l.dw, xb.data(), xi.data(), xw.data(), &x);
    build_resample_axis(l.sh, l.dh, yb.data(), yi.data(), yw.data(), &y);
  }
};
LevelAxes& level_axes() {
  static LevelAxes a;
  return a;
}

void resample_levels_body(const ChannelKernels& k, Planes& p) {
  LevelAxes& a = level_axes();
  for (const ApproxLevel& l : kApproxLevels) {
    a.build(l);
    for (int c = 0; c < kLevelChannels; ++c)
      k.resample(p.mag.data() + c * 32, kW, p.out.data() + c * l.dw * l.dh, l.dw, a.x, a.y, 0.95f, p.scratch.data());
  }
}

// The pyramid's whole level pass over the levels of BM_ResampleLevels: each level's 10
// channels resampled and post-smoothed (radius 1) into padded level planes (4 cells above
// and below, 3 left and right, as AcfInria's), by the fused entry (BM_LevelPass) and by the
// composition it replaced, resample into a plane then conv_tri into the level
// (BM_LevelPassComposed).
constexpr int kLevelPadH = 4, kLevelPadW = 3;
std::size_t padded_plane_floats(const ApproxLevel& l) {
  return static_cast<std::size_t>(l.dw + 2 * kLevelPadW) * static_cast<std::size_t>(l.dh + 2 * kLevelPadH);
}
struct LevelPassBuffers {
  std::vector<float> approx, smooth_scratch, levels;  // levels: every level's planes (4.3 MB, as the pyramid's pool)
  LevelPassBuffers()
      : approx(static_cast<std::size_t>(kMaxLevelLen) * kMaxLevelLen),
        smooth_scratch(static_cast<std::size_t>(kMaxLevelLen) * kMaxLevelLen) {
    std::size_t floats = 0;
    for (const ApproxLevel& l : kApproxLevels) floats += kLevelChannels * padded_plane_floats(l);
    levels.assign(floats, 0.0f);
  }
};
LevelPassBuffers& level_pass_buffers() {
  static LevelPassBuffers b;
  return b;
}
template <bool kFused>
void level_pass_body(const ChannelKernels& k, Planes& p) {
  LevelAxes& a = level_axes();
  LevelPassBuffers& b = level_pass_buffers();
  float* level = b.levels.data();
  for (const ApproxLevel& l : kApproxLevels) {
    a.build(l);
    const std::ptrdiff_t stride = l.dw + 2 * kLevelPadW;
    const std::size_t plane = padded_plane_floats(l);
    const float* src[kLevelChannels];
    float* dst[kLevelChannels];
    float ratio[kLevelChannels];
    for (int c = 0; c < kLevelChannels; ++c) {
      src[c] = p.mag.data() + c * 32;
      dst[c] = level + c * plane + kLevelPadH * stride + kLevelPadW;
      ratio[c] = c < 3 ? 1.0f : 0.95f;
    }
    if (kFused) {
      k.resample_smooth(src, kW, dst, stride, kLevelChannels, a.x, a.y, ratio, 1, p.scratch.data(),
                        b.smooth_scratch.data());
    } else {
      for (int c = 0; c < kLevelChannels; ++c) {
        k.resample(src[c], kW, b.approx.data(), l.dw, a.x, a.y, ratio[c], p.scratch.data());
        k.conv_tri(b.approx.data(), l.dw, dst[c], stride, l.dw, l.dh, 1, b.smooth_scratch.data());
      }
    }
    level += kLevelChannels * plane;
  }
}
void multiply_body(const ChannelKernels& k, Planes& p) { k.multiply(p.out.data(), kW, kW, kH, 0.999f); }

void run_kernel(benchmark::State& state, Isa isa, KernelBody body, Arithmetic arith) {
  const ChannelKernels& k = channel_kernels_for(isa, arith);
  Planes& p = planes();
  for (auto _ : state) {
    body(k, p);
    benchmark::DoNotOptimize(p.out.data());
    benchmark::ClobberMemory();
  }
}

void run_channels(benchmark::State& state, Isa isa, Arithmetic arith) {
  force_isa(isa);
  ChannelConfig cfg;
  cfg.arithmetic = arith;
  std::vector<std::uint8_t> buf(ChannelComputer::arena_bytes(cfg, kW, kH));
  Arena arena(buf.data(), buf.size());
  ChannelComputer chn;
  if (chn.init(cfg, kW, kH, arena) != Status::kOk) {
    state.SkipWithError("init failed");
    return;
  }
  const ImageView view{frame_rgb().data(), kW, kH, kW * 3, PixelFormat::kRgb8};
  ChannelPlanes out;
  for (auto _ : state) {
    chn.compute(view, &out);
    benchmark::DoNotOptimize(out.data);
  }
  state.counters["arena_MB"] = static_cast<double>(buf.size()) / 1e6;
}

void run_pyramid(benchmark::State& state, Isa isa, Arithmetic arith) {
  force_isa(isa);
  ChannelConfig cc;
  cc.arithmetic = arith;
  const PyramidConfig pc;
  std::vector<std::uint8_t> buf(Pyramid::arena_bytes(cc, pc, kW, kH));
  Arena arena(buf.data(), buf.size());
  Pyramid pyr;
  if (pyr.init(cc, pc, kW, kH, arena) != Status::kOk) {
    state.SkipWithError("init failed");
    return;
  }
  const ImageView view{frame_rgb().data(), kW, kH, kW * 3, PixelFormat::kRgb8};
  for (auto _ : state) {
    pyr.compute(view);
    benchmark::DoNotOptimize(pyr.level(0).channels.data);
  }
  // The memory a robot must set aside for the pyramid (the levels alone are ~5.7 MB of it).
  state.counters["arena_MB"] = static_cast<double>(buf.size()) / 1e6;
}

// Refuses (or allows again) the x86 kernels' rcpps/rsqrtps: they then gather from the tables.
void refuse_approx_hardware(bool refuse) {
#ifdef UBD_HAVE_AVX2
  avx2::allow_approx_hardware(!refuse);  // also AVX-512's switch (simd/channels/approx/approx_state.h)
#endif
#ifdef UBD_HAVE_SSE41
  sse41::allow_approx_hardware(!refuse);
#endif
}
void register_all() {
  struct Kernel {
    const char* name;
    KernelBody body;
  };
  const Kernel kernels[] = {
      {"BM_Luv", luv_body},
      {"BM_Gray", gray_body},
      {"BM_ConvTri1", conv_tri1_body},
      {"BM_ConvTri5", conv_tri5_body},
      {"BM_GradMag", grad_mag_body},
      {"BM_GradMagNorm", grad_mag_norm_body},
      {"BM_GradHist", grad_hist_body},
      {"BM_GradMagAcosIndex", grad_mag_acos_index_body},
      {"BM_GradHistAcosIndex", grad_hist_acos_index_body},
      {"BM_Lbp", lbp_body},
      {"BM_Aggregate", aggregate_body},
      {"BM_ResampleHalf", resample_body},
      {"BM_ResampleApprox", resample_approx_body},
      {"BM_ResampleLevels", resample_levels_body},
      {"BM_LevelPass", level_pass_body<true>},
      {"BM_LevelPassComposed", level_pass_body<false>},
      {"BM_Multiply", multiply_body},
  };
  for (Isa isa : kAllIsas) {
    if (!isa_available(isa)) continue;
    const std::string suffix = std::string("/640x480/") + isa_name(isa);
    for (const Kernel& k : kernels)
      benchmark::RegisterBenchmark((k.name + suffix).c_str(), run_kernel, isa, k.body, Arithmetic::kReference)
          ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_Channels" + suffix).c_str(), run_channels, isa, Arithmetic::kReference)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_Pyramid" + suffix).c_str(), run_pyramid, isa, Arithmetic::kReference)
        ->Unit(benchmark::kMillisecond);
  }
  // The portable arithmetic: <isa>_portable.
  for (Isa isa : kAllIsas) {
    if (!isa_available(isa)) continue;
    const std::string suffix = std::string("/640x480/") + isa_name(isa) + "_portable";
    const Arithmetic p = Arithmetic::kPortable;
    for (const Kernel& k : kernels)
      benchmark::RegisterBenchmark((k.name + suffix).c_str(), run_kernel, isa, k.body, p)
          ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_Channels" + suffix).c_str(), run_channels, isa, p)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_Pyramid" + suffix).c_str(), run_pyramid, isa, p)->Unit(benchmark::kMillisecond);
  }
  // The x86 kernels on a CPU whose rcpps/rsqrtps differ from the reference (they then gather
  // from the reference tables): the same runs with the instruction refused, <isa>_tables.
  for (Isa isa : {Isa::Sse41, Isa::Avx2, Isa::Avx512}) {
    if (!isa_available(isa)) continue;
    const std::string suffix = std::string("/640x480/") + isa_name(isa) + "_tables";
    auto with_tables = [](auto run) {
      return [run](benchmark::State& state) {
        refuse_approx_hardware(true);
        run(state);
        refuse_approx_hardware(false);
      };
    };
    for (const Kernel& k : kernels)
      benchmark::RegisterBenchmark((k.name + suffix).c_str(), with_tables([isa, k](benchmark::State& st) {
                                     run_kernel(st, isa, k.body, Arithmetic::kReference);
                                   }))
          ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_Channels" + suffix).c_str(), with_tables([isa](benchmark::State& st) {
                                   run_channels(st, isa, Arithmetic::kReference);
                                 }))
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_Pyramid" + suffix).c_str(), with_tables([isa](benchmark::State& st) {
                                   run_pyramid(st, isa, Arithmetic::kReference);
                                 }))
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace
}  // namespace ubd

int main(int argc, char** argv) { return ubd::bench::run_benchmarks(argc, argv, ubd::register_all); }
