// Where the pyramid's time goes: its parts at 640x480, each run alone on the same frame, next
// to the whole pyramid in the same run (single thread, once per ISA this CPU runs).
//   BM_PyramidPart/convert/<isa>         RGB frame -> LUV planes (the pyramid's first step)
//   BM_PyramidPart/octave_images/<isa>   LUV -> the exact octaves' images (1/2 from the frame,
//                                        the smaller ones from 1/2, as chnsPyramid does)
//   BM_PyramidPart/exact_channels/<isa>  the channels of every exact octave (from those images)
//   BM_PyramidPart/whole/<isa>           the whole pyramid (= BM_Pyramid/640x480/<isa>)
// The rest of `whole` is the approximated levels: resampling, post-smoothing, padding. The
// level-0 channels run strip by strip with the conversion in the pyramid; here the conversion
// is separate, so convert + exact_channels slightly overstates that part.
//   pyramid_parts_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "bench/bench_main.h"
#include "bench/bench_frame.h"
#include "engine/channels/channels.h"
#include "engine/channels/pyramid.h"
#include "simd/channel_kernels.h"
#include "simd/isa.h"

namespace ubd {
namespace {

using bench::frame_rgb;
using bench::kFrameH;
using bench::kFrameW;

constexpr int kPlanes = 3;  // L, U, V

// An image of kPlanes float planes.
struct LuvImage {
  int width = 0, height = 0;
  std::vector<float> data;
  float* plane(int i) { return data.data() + static_cast<std::size_t>(i) * width * height; }
  const float* plane(int i) const { return data.data() + static_cast<std::size_t>(i) * width * height; }
  void resize(int w, int h) {
    width = w;
    height = h;
    data.assign(static_cast<std::size_t>(kPlanes) * w * h, 0.0f);
  }
};

// The frame in LUV, and the exact octaves' image sizes of the default pyramid (as its levels
// hold them: interior cells times shrink). `ok` is false when the pyramid could not be made.
struct Setup {
  ChannelConfig channels;
  PyramidConfig pyramid;
  LuvImage full;
  std::vector<int> octave_w, octave_h;  // exact levels other than scale 1, largest first
  bool ok = false;
  Setup() {
    full.resize(kFrameW, kFrameH);
    float* colour[3] = {full.plane(0), full.plane(1), full.plane(2)};
    const ImageView view{frame_rgb().data(), kFrameW, kFrameH, kFrameW * 3, PixelFormat::kRgb8};
    ChannelComputer::convert(view, channels, colour, nullptr, kFrameW);
    std::vector<std::uint8_t> buf(Pyramid::arena_bytes(channels, pyramid, kFrameW, kFrameH));
    Arena arena(buf.data(), buf.size());
    Pyramid pyr;
    if (pyr.init(channels, pyramid, kFrameW, kFrameH, arena) != Status::kOk || pyr.compute(view) != Status::kOk) return;
    const int shrink = channels.shrink;
    const int pad_w = static_cast<int>(std::round(static_cast<double>(pyramid.pad_w) / shrink));
    const int pad_h = static_cast<int>(std::round(static_cast<double>(pyramid.pad_h) / shrink));
    for (int i = 0; i < pyr.level_count(); ++i) {
      const PyramidLevel& level = pyr.level(i);
      if (!level.exact || level.scale == 1.0f) continue;
      octave_w.push_back((level.channels.width - 2 * pad_w) * shrink);
      octave_h.push_back((level.channels.height - 2 * pad_h) * shrink);
    }
    ok = !octave_w.empty();
  }
};

const Setup& setup() {
  static const Setup s;
  return s;
}

// Forces the ISA and returns the shared setup, or null (the benchmark skipped with an error)
// when the benchmark pyramid could not be made.
const Setup* prepare(benchmark::State& state, Isa isa) {
  force_isa(isa);
  const Setup& s = setup();
  if (s.ok) return &s;
  state.SkipWithError("the pyramid of the benchmark frame could not be made");
  return nullptr;
}

// Every plane of `from` resampled to `to`'s size with `k`.
void resample_image(const ChannelKernels& k, const LuvImage& from, LuvImage* to, std::vector<int>* axes,
                    std::vector<float>* weights, std::vector<float>* scratch) {
  const std::size_t cap_x = resample_axis_capacity(from.width, to->width);
  const std::size_t cap_y = resample_axis_capacity(from.height, to->height);
  axes->resize(static_cast<std::size_t>(to->width + to->height + 2) + cap_x + cap_y);
  weights->resize(cap_x + cap_y);
  int* x_begin = axes->data();
  int* y_begin = x_begin + to->width + 1;
  int* x_index = y_begin + to->height + 1;
  int* y_index = x_index + cap_x;
  ResampleAxis ax, ay;
  build_resample_axis(from.width, to->width, x_begin, x_index, weights->data(), &ax);
  build_resample_axis(from.height, to->height, y_begin, y_index, weights->data() + cap_x, &ay);
  scratch->resize(resample_scratch_floats(ax, ay));
  const float ratio = 1.0f / static_cast<float>(1 + 1e-6);  // imResampleMex's bias, as the pyramid
  for (int i = 0; i < kPlanes; ++i)
    k.resample(from.plane(i), from.width, to->plane(i), to->width, ax, ay, ratio, scratch->data());
}

void run_convert(benchmark::State& state, Isa isa) {
  const Setup* setup_or_null = prepare(state, isa);
  if (setup_or_null == nullptr) return;
  const Setup& s = *setup_or_null;
  LuvImage out;
  out.resize(kFrameW, kFrameH);
  float* colour[3] = {out.plane(0), out.plane(1), out.plane(2)};
  const ImageView view{frame_rgb().data(), kFrameW, kFrameH, kFrameW * 3, PixelFormat::kRgb8};
  for (auto _ : state) {
    ChannelComputer::convert(view, s.channels, colour, nullptr, kFrameW);
    benchmark::DoNotOptimize(out.data.data());
  }
}

// The octave images: the first from the frame, the others from the first (scale 1/2).
std::vector<LuvImage> make_octaves(const Setup& s) {
  std::vector<LuvImage> octaves(s.octave_w.size());
  for (std::size_t i = 0; i < octaves.size(); ++i) octaves[i].resize(s.octave_w[i], s.octave_h[i]);
  return octaves;
}
void resample_octaves(const ChannelKernels& k, const Setup& s, std::vector<LuvImage>* octaves, std::vector<int>* axes,
                      std::vector<float>* weights, std::vector<float>* scratch) {
  for (std::size_t i = 0; i < octaves->size(); ++i)
    resample_image(k, i == 0 ? s.full : (*octaves)[0], &(*octaves)[i], axes, weights, scratch);
}

// The octave images resampled once, outside the timed loop.
std::vector<LuvImage> resampled_octaves(const Setup& s) {
  std::vector<LuvImage> octaves = make_octaves(s);
  std::vector<int> axes;
  std::vector<float> weights, scratch;
  resample_octaves(channel_kernels(Arithmetic::kReference), s, &octaves, &axes, &weights, &scratch);
  return octaves;
}

void run_octave_images(benchmark::State& state, Isa isa) {
  const Setup* setup_or_null = prepare(state, isa);
  if (setup_or_null == nullptr) return;
  const Setup& s = *setup_or_null;
  std::vector<LuvImage> octaves = make_octaves(s);
  std::vector<int> axes;
  std::vector<float> weights, scratch;
  const ChannelKernels& k = channel_kernels(Arithmetic::kReference);  // resample: the same in both
  for (auto _ : state) {
    resample_octaves(k, s, &octaves, &axes, &weights, &scratch);
    benchmark::DoNotOptimize(octaves.back().data.data());
  }
}

void run_exact_channels(benchmark::State& state, Isa isa) {
  const Setup* setup_or_null = prepare(state, isa);
  if (setup_or_null == nullptr) return;
  const Setup& s = *setup_or_null;
  const std::vector<LuvImage> octaves = resampled_octaves(s);
  std::vector<const LuvImage*> images{&s.full};
  for (const LuvImage& o : octaves) images.push_back(&o);
  const ChannelComputer::Input input = ChannelComputer::Input::kConvertedOnly;
  std::vector<std::uint8_t> buf(ChannelComputer::arena_bytes(s.channels, kFrameW, kFrameH, input));
  Arena arena(buf.data(), buf.size());
  ChannelComputer chn;
  if (chn.init(s.channels, kFrameW, kFrameH, arena, input) != Status::kOk) {
    state.SkipWithError("init failed");
    return;
  }
  for (auto _ : state) {
    for (const LuvImage* img : images) {
      ConvertedImage converted;
      for (int i = 0; i < kPlanes; ++i) converted.colour[i] = img->plane(i);
      converted.width = img->width;
      converted.height = img->height;
      converted.stride = img->width;
      ChannelPlanes out;
      if (chn.compute_converted(converted, &out) != Status::kOk) {
        state.SkipWithError("compute_converted failed");
        return;
      }
      benchmark::DoNotOptimize(out.data);
    }
  }
  state.counters["octaves"] = static_cast<double>(images.size());
}

void run_whole(benchmark::State& state, Isa isa) {
  const Setup* setup_or_null = prepare(state, isa);
  if (setup_or_null == nullptr) return;
  const Setup& s = *setup_or_null;
  std::vector<std::uint8_t> buf(Pyramid::arena_bytes(s.channels, s.pyramid, kFrameW, kFrameH));
  Arena arena(buf.data(), buf.size());
  Pyramid pyr;
  if (pyr.init(s.channels, s.pyramid, kFrameW, kFrameH, arena) != Status::kOk) {
    state.SkipWithError("init failed");
    return;
  }
  const ImageView view{frame_rgb().data(), kFrameW, kFrameH, kFrameW * 3, PixelFormat::kRgb8};
  for (auto _ : state) {
    if (pyr.compute(view) != Status::kOk) {
      state.SkipWithError("compute failed");
      return;
    }
    benchmark::DoNotOptimize(pyr.level(0).channels.data);
  }
  state.counters["levels"] = static_cast<double>(pyr.level_count());
}

void register_all() {
  struct Part {
    const char* name;
    void (*run)(benchmark::State&, Isa);
  };
  const Part parts[] = {{"convert", run_convert},
                        {"octave_images", run_octave_images},
                        {"exact_channels", run_exact_channels},
                        {"whole", run_whole}};
  for (Isa isa : kAllIsas) {
    if (!isa_available(isa)) continue;
    for (const Part& p : parts)
      benchmark::RegisterBenchmark((std::string("BM_PyramidPart/") + p.name + "/" + isa_name(isa)).c_str(),
                                   [isa, run = p.run](benchmark::State& st) { run(st, isa); })
          ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace
}  // namespace ubd

int main(int argc, char** argv) { return ubd::bench::run_benchmarks(argc, argv, ubd::register_all); }
