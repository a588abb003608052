// ChannelKernels::resample_smooth (the pyramid's fused level pass) on every ISA against its
// specification, the scalar resample followed by the scalar conv_tri: bit for bit, on
// random planes of awkward sizes (1x1, 2x2, widths around the 8 and 16 lanes), the
// approximated levels' shrink factors (0.55 - 0.92) and enlargements (1.1 - 1.6), the
// pyramid's own level sizes, several planes per call with their own ratios, every
// post-smoothing radius path (0, the fused 1, the composed 2 and 5), and that neither the
// scratch beyond its stated sizes nor anything of dst outside the planes' interiors is written.
// The AVX fused passes are also run alone (resample_smooth_fused): they must take the
// pyramid's level shapes, and refuse, writing nothing, what they leave to the composition
// (so a pass that refused everything would not hide behind its fallback).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "simd/channel_kernels.h"
#include "simd/isa.h"
#if defined(UBD_HAVE_AVX2)
#include "simd/resample/resample_smooth_fused.h"
#endif
#include "tests/support/isa_under_test.h"
#include "tests/support/resample_axis.h"

namespace ubd {
namespace {

constexpr float kSentinel = -12345.5f;
constexpr int kPad = 3;  // a level's padding around each interior (as the pyramid's)

using test::Axis;

// `count` planes of w x h inside a padding of kPad, one after the other in one buffer
// (a level's layout), filled with sentinels.
struct Level {
  int width, height, count;
  std::ptrdiff_t stride;
  std::size_t plane_floats;
  std::vector<float> storage;
  Level(int w, int h, int n)
      : width(w), height(h), count(n), stride(w + 2 * kPad),
        plane_floats(static_cast<std::size_t>(stride) * (h + 2 * kPad)), storage(plane_floats * n, kSentinel) {}
  float* interior(int p) { return storage.data() + p * plane_floats + kPad * stride + kPad; }
};

// Source planes sharing one stride (wider than the plane): values in [-1, 1] with zeros of
// both signs mixed in (a sum that stays -0 in the scalar kernel must stay -0) and a few
// infinities of both signs (their sums and the NaNs of inf - inf must match too).
struct Sources {
  int width, height;
  std::ptrdiff_t stride;
  std::vector<std::vector<float>> planes;
  std::vector<const float*> pointers;
  Sources(int w, int h, int n, std::mt19937* rng) : width(w), height(h), stride(w + 5), planes(n) {
    std::uniform_real_distribution<float> u(-1.f, 1.f);
    std::uniform_int_distribution<int> pick(0, 199);
    const float inf = std::numeric_limits<float>::infinity();
    for (auto& p : planes) {
      p.assign(static_cast<std::size_t>(stride) * h, kSentinel);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const int k = pick(*rng);
          p[y * stride + x] = k < 20 ? -0.0f : k < 40 ? 0.0f : k == 40 ? inf : k == 41 ? -inf : u(*rng);
        }
      pointers.push_back(p.data());
    }
  }
};

std::string shape(const Sources& s, int dw, int dh, int radius) {
  return std::to_string(s.width) + "x" + std::to_string(s.height) + " -> " + std::to_string(dw) + "x" +
         std::to_string(dh) + " r" + std::to_string(radius);
}

// Runs `isa`'s resample_smooth on s (to dw x dh), with scratch exactly as large as stated
// followed by sentinels.
Level run(Isa isa, const Sources& s, const Axis& x, const Axis& y, const std::vector<float>& ratio, int radius,
          ::testing::AssertionResult* scratch_ok) {
  const int dw = x.axis.dst_len, dh = y.axis.dst_len, n = static_cast<int>(s.planes.size());
  Level out(dw, dh, n);
  std::vector<float*> dst;
  for (int p = 0; p < n; ++p) dst.push_back(out.interior(p));
  const std::size_t resample_need = resample_scratch_floats(x.axis, y.axis);
  const std::size_t smooth_need = conv_tri_scratch_floats(dw, dh);
  std::vector<float> resample_scratch(resample_need + 64, kSentinel), smooth_scratch(smooth_need + 64, kSentinel);
  channel_kernels_for(isa).resample_smooth(s.pointers.data(), s.stride, dst.data(), out.stride, n, x.axis, y.axis,
                                           ratio.data(), radius, resample_scratch.data(), smooth_scratch.data());
  *scratch_ok = ::testing::AssertionSuccess();
  for (std::size_t i = resample_need; i < resample_scratch.size(); ++i)
    if (test::float_bits(resample_scratch[i]) != test::float_bits(kSentinel))
      *scratch_ok = ::testing::AssertionFailure() << "resample scratch overrun at " << i;
  for (std::size_t i = smooth_need; i < smooth_scratch.size(); ++i)
    if (test::float_bits(smooth_scratch[i]) != test::float_bits(kSentinel))
      *scratch_ok = ::testing::AssertionFailure() << "smooth scratch overrun at " << i;
  return out;
}

// The specification, spelled out: scalar resample into a plane of its own, then the scalar
// triangle filter from that plane into the level's interior.
Level composition(const Sources& s, const Axis& x, const Axis& y, const std::vector<float>& ratio, int radius) {
  const ChannelKernels& k = channel_kernels_for(Isa::Scalar);
  const int dw = x.axis.dst_len, dh = y.axis.dst_len, n = static_cast<int>(s.planes.size());
  Level out(dw, dh, n);
  std::vector<float> resampled(static_cast<std::size_t>(dw) * dh), scratch(resample_scratch_floats(x.axis, y.axis)),
      smooth_scratch(conv_tri_scratch_floats(dw, dh));
  for (int p = 0; p < n; ++p) {
    k.resample(s.pointers[p], s.stride, resampled.data(), dw, x.axis, y.axis, ratio[p], scratch.data());
    k.conv_tri(resampled.data(), dw, out.interior(p), out.stride, dw, dh, radius, smooth_scratch.data());
  }
  return out;
}

::testing::AssertionResult same_bits(const Level& want, const Level& got, const std::string& tag) {
  for (std::size_t i = 0; i < want.storage.size(); ++i)
    if (test::float_bits(want.storage[i]) != test::float_bits(got.storage[i])) {
      const std::size_t p = i / want.plane_floats, in = i % want.plane_floats;
      return ::testing::AssertionFailure()
             << tag << ": plane " << p << " row " << in / want.stride - kPad << " column "
             << static_cast<long>(in % want.stride) - kPad << " want " << want.storage[i] << " got " << got.storage[i];
    }
  return ::testing::AssertionSuccess();
}

// Every ISA (the scalar table included) against the composition, for one shape.
void check_shape(int sw, int sh, int dw, int dh, int radius, int planes, std::mt19937* rng) {
  const Sources s(sw, sh, planes, rng);
  const Axis x(sw, dw), y(sh, dh);
  std::vector<float> ratio;
  for (int p = 0; p < planes; ++p) ratio.push_back(p == 0 ? 1.0f : 0.9f + 0.03f * static_cast<float>(p));
  const Level want = composition(s, x, y, ratio, radius);
  std::vector<Isa> isas = {Isa::Scalar};
  for (Isa isa : test::available_vector_isas()) isas.push_back(isa);
  for (Isa isa : isas) {
    const std::string tag = std::string(isa_name(isa)) + " " + shape(s, dw, dh, radius);
    ::testing::AssertionResult scratch_ok = ::testing::AssertionSuccess();
    const Level got = run(isa, s, x, y, ratio, radius, &scratch_ok);
    EXPECT_TRUE(scratch_ok) << tag;
    EXPECT_TRUE(same_bits(want, got, tag));
  }
}

int scaled(int len, double factor) { return std::max(1, static_cast<int>(std::lround(len * factor))); }

TEST(ResampleSmooth, TinyPlanes) {
  std::mt19937 rng(1);
  for (int radius : {0, 1, 2})
    for (int s : {1, 2, 3})
      for (int d : {1, 2, 3}) check_shape(s, s, d, d, radius, 2, &rng);
}

TEST(ResampleSmooth, WidthsAroundTheLanesAtLevelFactors) {
  std::mt19937 rng(2);
  for (double factor : {0.55, 0.6, 0.68, 0.75, 0.84, 0.92, 1.09, 1.19, 1.3, 1.41, 1.6})
    for (int dw : {15, 16, 17, 31, 32, 33, 47, 49})
      for (int dh : {1, 2, 5, 17}) check_shape(scaled(dw, 1 / factor), scaled(dh, 1 / factor), dw, dh, 1, 3, &rng);
}

TEST(ResampleSmooth, ThePyramidsLevels) {
  // Every approximated level of a 640x480 frame (AcfInria: 10 channels, exact levels of
  // 160x120, 80x60 and 40x30 cells), as in bench/channels_bench.cpp's BM_LevelPass.
  struct Shape {
    int sw, sh, dw, dh;
  };
  const Shape shapes[] = {{160, 120, 147, 110}, {160, 120, 113, 85}, {80, 60, 104, 78},
                          {80, 60, 56, 42},     {40, 30, 52, 39},    {40, 30, 33, 25}};
  std::mt19937 rng(3);
  for (const Shape& s : shapes) check_shape(s.sw, s.sh, s.dw, s.dh, 1, 10, &rng);
}

TEST(ResampleSmooth, OtherRadiiTakeTheComposition) {
  std::mt19937 rng(4);
  for (int radius : {2, 5})
    for (int dw : {7, 16, 33}) check_shape(scaled(dw, 1.3), 20, dw, 16, radius, 2, &rng);
}

TEST(ResampleSmooth, AxesTheFusedPassRefuses) {
  // Exact 2:1 shrinks in x (the AVX kernels' own row paths), shrinks below about 1/3 (more
  // taps than the permute plan holds), rows of more outputs than its groups hold, rows wider
  // than the fused ring (1024), and heights shrunk past 64 taps per output row: the
  // composition runs instead (FusedPassRefusals checks which pass refuses what).
  std::mt19937 rng(5);
  check_shape(66, 12, 33, 6, 1, 2, &rng);
  check_shape(100, 9, 22, 4, 1, 2, &rng);
  check_shape(2100, 3, 1800, 3, 1, 1, &rng);
  check_shape(1100, 5, 1040, 4, 1, 1, &rng);
  check_shape(1100, 5, 1024, 4, 1, 1, &rng);
  check_shape(40, 200, 33, 3, 1, 2, &rng);
}

TEST(ResampleSmooth, ColumnTapsBeyondTheUnrolledOnes) {
  // Heights shrunk by 1/2.5, about 1/6 and 1/20 (3-4, 7-8 and 21 taps per output row) under
  // a row axis the permute plan takes: the fused pass' unrolled and general column loops.
  std::mt19937 rng(7);
  for (int sh : {25, 61, 200}) check_shape(40, sh, 33, 10, 1, 2, &rng);
}

TEST(ResampleSmooth, NoPlanesWritesNothing) {
  std::mt19937 rng(6);
  const Axis x(20, 17), y(20, 17);
  std::vector<Isa> isas = {Isa::Scalar};
  for (Isa isa : test::available_vector_isas()) isas.push_back(isa);
  for (Isa isa : isas) {
    const Sources s(20, 20, 1, &rng);
    Level out(17, 17, 1);
    float* dst = out.interior(0);
    std::vector<float> scratch(resample_scratch_floats(x.axis, y.axis)), smooth(conv_tri_scratch_floats(17, 17));
    const float ratio = 1;
    channel_kernels_for(isa).resample_smooth(s.pointers.data(), s.stride, &dst, out.stride, 0, x.axis, y.axis, &ratio,
                                             1, scratch.data(), smooth.data());
    for (float v : out.storage) ASSERT_EQ(test::float_bits(v), test::float_bits(kSentinel)) << isa_name(isa);
  }
}

// A dst plane inside its own source (the kernel's contract forbids it, but a broken caller
// must get the composition's result, not a silently different one): every ISA in place, as
// the scalar table in place.
TEST(ResampleSmooth, DstOverlappingSrcGivesTheComposition) {
  std::mt19937 rng(8);
  const Sources s(40, 30, 1, &rng);
  const Axis x(40, 33), y(30, 25);
  auto in_place = [&](Isa isa) {
    // dst from source row 20 on: the fused schedule would write it before the row pass
    // (16 rows at a time) has read those rows.
    std::vector<float> plane = s.planes[0];
    plane.resize(static_cast<std::size_t>(s.stride) * 46, kSentinel);
    const float* src = plane.data();
    float* dst = plane.data() + 20 * s.stride + 1;
    const float ratio = 0.95f;
    std::vector<float> scratch(resample_scratch_floats(x.axis, y.axis)), smooth(conv_tri_scratch_floats(33, 25));
    channel_kernels_for(isa).resample_smooth(&src, s.stride, &dst, s.stride, 1, x.axis, y.axis, &ratio, 1,
                                             scratch.data(), smooth.data());
    return plane;
  };
  const std::vector<float> want = in_place(Isa::Scalar);
  for (Isa isa : test::available_vector_isas()) {
    const std::vector<float> got = in_place(isa);
    for (std::size_t i = 0; i < want.size(); ++i)
      ASSERT_EQ(test::float_bits(got[i]), test::float_bits(want[i])) << isa_name(isa) << " at " << i;
  }
}

#if defined(UBD_HAVE_AVX2)
using FusedPass = bool (*)(const float* const*, std::ptrdiff_t, float* const*, std::ptrdiff_t, int, const ResampleAxis&,
                           const ResampleAxis&, const float*, int, float*);

struct NamedFusedPass {
  Isa isa;
  FusedPass run;
};

// The fused passes this CPU runs.
std::vector<NamedFusedPass> fused_passes() {
  std::vector<NamedFusedPass> out;
  if (isa_available(Isa::Avx2)) out.push_back({Isa::Avx2, avx2::resample_smooth_fused});
#if defined(UBD_HAVE_AVX512)
  if (isa_available(Isa::Avx512)) out.push_back({Isa::Avx512, avx512::resample_smooth_fused});
#endif
  return out;
}

// Runs the fused pass alone on `planes` random planes sw x sh -> dw x dh; when it takes the
// call, its output must be the composition's, and when it refuses, dst and the resampling
// scratch must be untouched. Returns whether it took the call.
bool fused_takes(const NamedFusedPass& pass, int sw, int sh, int dw, int dh, int radius, int planes,
                 std::mt19937* rng) {
  const Sources s(sw, sh, planes, rng);
  const Axis x(sw, dw), y(sh, dh);
  std::vector<float> ratio(planes, 0.93f);
  Level out(dw, dh, planes);
  std::vector<float*> dst;
  for (int p = 0; p < planes; ++p) dst.push_back(out.interior(p));
  std::vector<float> scratch(resample_scratch_floats(x.axis, y.axis), kSentinel);
  const std::string tag = std::string(isa_name(pass.isa)) + " " + shape(s, dw, dh, radius);
  const bool taken = pass.run(s.pointers.data(), s.stride, dst.data(), out.stride, planes, x.axis, y.axis, ratio.data(),
                              radius, scratch.data());
  if (taken) {
    EXPECT_TRUE(same_bits(composition(s, x, y, ratio, radius), out, tag));
  } else {
    const Level untouched(dw, dh, planes);
    EXPECT_TRUE(same_bits(untouched, out, tag + " (refused)"));
    for (float v : scratch) EXPECT_EQ(test::float_bits(v), test::float_bits(kSentinel)) << tag << " (refused)";
  }
  return taken;
}

TEST(ResampleSmooth, FusedPassTakesThePyramidsLevels) {
  const auto passes = fused_passes();
  if (passes.empty()) GTEST_SKIP() << "no AVX2 on this CPU";
  // The approximated levels of a 640x480 frame (as ThePyramidsLevels), 10 channels per call.
  struct Shape {
    int sw, sh, dw, dh;
  };
  const Shape shapes[] = {{160, 120, 147, 110}, {160, 120, 113, 85}, {80, 60, 104, 78},
                          {80, 60, 56, 42},     {40, 30, 52, 39},    {40, 30, 33, 25}};
  std::mt19937 rng(9);
  for (const NamedFusedPass& pass : passes)
    for (const Shape& sh : shapes)
      EXPECT_TRUE(fused_takes(pass, sh.sw, sh.sh, sh.dw, sh.dh, 1, 10, &rng))
          << isa_name(pass.isa) << " " << sh.sw << "x" << sh.sh << " -> " << sh.dw << "x" << sh.dh;
}

TEST(ResampleSmooth, FusedPassRefusals) {
  const auto passes = fused_passes();
  if (passes.empty()) GTEST_SKIP() << "no AVX2 on this CPU";
  std::mt19937 rng(10);
  for (const NamedFusedPass& pass : passes) {
    const char* isa = isa_name(pass.isa);
    for (int radius : {0, 2, 5})
      EXPECT_FALSE(fused_takes(pass, 40, 30, 33, 25, radius, 2, &rng)) << isa << " r" << radius;
    EXPECT_FALSE(fused_takes(pass, 66, 12, 33, 6, 1, 2, &rng)) << isa << ": x an exact 2:1 shrink";
    EXPECT_FALSE(fused_takes(pass, 100, 9, 22, 4, 1, 2, &rng)) << isa << ": more taps than the permute plan holds";
    EXPECT_FALSE(fused_takes(pass, 2100, 3, 1800, 3, 1, 1, &rng)) << isa << ": more groups than the permute plan holds";
    EXPECT_FALSE(fused_takes(pass, 1100, 5, 1040, 4, 1, 1, &rng)) << isa << ": rows wider than the ring";
    EXPECT_FALSE(fused_takes(pass, 40, 200, 33, 3, 1, 2, &rng)) << isa << ": more than 64 column taps";
    // 1024 outputs: 64 groups of 16 on AVX-512 (fused, the ring's full width), at least 128
    // groups of at most 8 on AVX2 (more than the plan's 96: the composition).
    EXPECT_EQ(fused_takes(pass, 1100, 5, 1024, 4, 1, 1, &rng), pass.isa == Isa::Avx512) << isa << ": 1024 outputs";
  }
}

TEST(ResampleSmooth, FusedPassRefusesOverlap) {
  const auto passes = fused_passes();
  if (passes.empty()) GTEST_SKIP() << "no AVX2 on this CPU";
  std::mt19937 rng(11);
  const Sources s(40, 30, 2, &rng);
  const Axis x(40, 33), y(30, 25);
  const float ratio[2] = {1.0f, 0.9f};
  for (const NamedFusedPass& pass : passes)
    for (int in_plane : {0, 1}) {  // dst 1 inside src 0 or inside src 1
      std::vector<float> plane = s.planes[in_plane], own(s.planes[0].size(), kSentinel);
      const std::vector<float> before = plane;
      const float* src[2] = {in_plane == 0 ? plane.data() : s.pointers[0],
                             in_plane == 1 ? plane.data() : s.pointers[1]};
      float* dst[2] = {own.data(), plane.data() + 2 * s.stride + 3};
      std::vector<float> scratch(resample_scratch_floats(x.axis, y.axis));
      EXPECT_FALSE(pass.run(src, s.stride, dst, s.stride, 2, x.axis, y.axis, ratio, 1, scratch.data()))
          << isa_name(pass.isa) << " dst 1 in src " << in_plane;
      for (std::size_t i = 0; i < plane.size(); ++i)
        ASSERT_EQ(test::float_bits(plane[i]), test::float_bits(before[i])) << isa_name(pass.isa) << " at " << i;
    }
}
#endif

}  // namespace
}  // namespace ubd
