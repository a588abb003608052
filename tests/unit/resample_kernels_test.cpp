// The vector resample kernels (simd/resample/resample_vector.h, and AVX-512's permute row pass,
// simd/resample/resample_permute_plan.h) against the scalar specification, bit for bit, on the paths
// of their schedule: the exact 2:1 row path (odd output widths, widths below a vector, axes
// that look like it but are not), the transposed row pass (row counts that are no multiple
// of a vector, the pyramid's approximated-level sizes, enlargements, single rows and
// columns), the permute row pass (every scale from 1/2 to 1 on awkward widths, axes it must
// refuse), signed zeros, infinities and NaNs, in-place calls, and that neither scratch
// beyond resample_scratch_floats() nor dst outside its rows is written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <initializer_list>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "simd/channel_kernels.h"
#include "simd/isa.h"
#include "simd/resample/resample_permute_plan.h"
#if defined(UBD_HAVE_AVX2)
#include "simd/resample/resample_plan_avx2.h"
#endif
#if defined(UBD_HAVE_AVX512)
#include "simd/resample/resample_plan_avx512.h"
#endif
#include "tests/support/isa_under_test.h"
#include "tests/support/resample_axis.h"

namespace ubd {
namespace {

constexpr float kSentinel = -12345.5f;

std::vector<Isa> vector_isas() { return test::available_vector_isas(); }

std::uint32_t bits(float f) { return test::float_bits(f); }

using test::Axis;

// A width x height plane in storage with a row stride of width + 3, sentinels around.
struct Plane {
  int width, height;
  std::ptrdiff_t stride;
  std::vector<float> storage;
  Plane(int w, int h)
      : width(w), height(h), stride(w + 3), storage(static_cast<std::size_t>(stride) * h + 8, kSentinel) {}
  float* data() { return storage.data() + 1; }
  const float* data() const { return storage.data() + 1; }
  float& at(int x, int y) { return data()[y * stride + x]; }
};

// Values in [-1, 1] with exact zeros of both signs mixed in (a sum that stays -0 in the
// scalar kernel must stay -0: a vector path adding a +0 would turn it into +0).
Plane random_plane(int w, int h, std::mt19937* rng) {
  Plane p(w, h);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  std::uniform_int_distribution<int> pick(0, 5);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int k = pick(*rng);
      p.at(x, y) = k == 0 ? -0.0f : k == 1 ? 0.0f : u(*rng);
    }
  return p;
}

// How outputs must match: bit for bit, or so with any NaN matching any NaN. Which NaN a sum
// of two NaNs gives is not the kernels' to choose: x86 returns the first operand's, and the
// compiler may swap the operands of an addition (scalar or vector) as it sees fit.
enum class Match { kBits, kBitsAnyNaN };

bool same_value(float a, float b, Match m) {
  return bits(a) == bits(b) || (m == Match::kBitsAnyNaN && std::isnan(a) && std::isnan(b));
}

// dst = resample(src) on `isa` and on scalar: equal bits inside dst, dst's padding and the
// scratch beyond resample_scratch_floats() untouched.
::testing::AssertionResult same_as_scalar(Isa isa, const Plane& src, const ResampleAxis& x, const ResampleAxis& y,
                                          float ratio, const std::string& what, Match match = Match::kBits) {
  const std::size_t need = resample_scratch_floats(x, y);
  std::vector<float> scratch(need + 64, kSentinel);
  Plane ref(x.dst_len, y.dst_len), got(x.dst_len, y.dst_len);
  channel_kernels_for(Isa::Scalar)
      .resample(src.data(), src.stride, ref.data(), ref.stride, x, y, ratio, scratch.data());
  std::fill(scratch.begin(), scratch.end(), kSentinel);
  channel_kernels_for(isa).resample(src.data(), src.stride, got.data(), got.stride, x, y, ratio, scratch.data());
  const std::string tag = std::string(isa_name(isa)) + " " + what + " (" + std::to_string(x.src_len) + "x" +
                          std::to_string(y.src_len) + " -> " + std::to_string(x.dst_len) + "x" +
                          std::to_string(y.dst_len) + ")";
  for (std::size_t i = need; i < scratch.size(); ++i)
    if (bits(scratch[i]) != bits(kSentinel))
      return ::testing::AssertionFailure() << tag << ": scratch overrun at " << i;
  for (std::size_t i = 0; i < got.storage.size(); ++i)
    if (!same_value(ref.storage[i], got.storage[i], match))
      return ::testing::AssertionFailure()
             << tag << ": storage element " << i << " scalar " << ref.storage[i] << " simd " << got.storage[i];
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult resample_ok(Isa isa, const Plane& src, int dw, int dh, float ratio, const std::string& what,
                                       Match match = Match::kBits) {
  const Axis x(src.width, dw), y(src.height, dh);
  return same_as_scalar(isa, src, x.axis, y.axis, ratio, what, match);
}

#define REQUIRE_VECTOR_ISA() \
  if (vector_isas().empty()) GTEST_SKIP() << "only the scalar channel kernels are compiled in"

TEST(ResampleKernels, ExactHalvingEveryWidthAndHeight) {
  REQUIRE_VECTOR_ISA();
  std::mt19937 rng(11);
  for (Isa isa : vector_isas())
    for (int dw : {1, 2, 3, 4, 5, 7, 8, 9, 15, 16, 17, 31, 33, 160, 161})
      for (int dh : {1, 2, 3, 5, 8, 9}) {
        const Plane src = random_plane(2 * dw, 2 * dh, &rng);
        EXPECT_TRUE(resample_ok(isa, src, dw, dh, 1.f, "halving"));
        EXPECT_TRUE(resample_ok(isa, src, dw, dh, 1.0f / static_cast<float>(1 + 1e-6), "halving, pyramid ratio"));
      }
}

TEST(ResampleKernels, NearHalvingOddSources) {
  // 2w + 1 -> w is no exact 2:1 shrink (three taps for some outputs): the general row pass.
  REQUIRE_VECTOR_ISA();
  std::mt19937 rng(12);
  for (Isa isa : vector_isas())
    for (int dw : {1, 3, 7, 8, 9, 17, 160}) {
      const Plane src = random_plane(2 * dw + 1, 2 * 5 + 1, &rng);
      EXPECT_TRUE(resample_ok(isa, src, dw, 5, 1.f, "near halving"));
    }
}

TEST(ResampleKernels, HalvingShapedAxesWithOtherWeights) {
  // Taps 2d and 2d + 1 as a halving has, but weights that vary per output, or a lone
  // output with one tap: the exact 2:1 row path must not take them (it assumes one
  // weight per tap position).
  REQUIRE_VECTOR_ISA();
  std::mt19937 rng(13);
  const int dw = 21, sw = 2 * dw;
  std::vector<int> begin(dw + 1), index(2 * dw);
  std::vector<float> weight(2 * dw);
  for (int d = 0; d <= dw; ++d) begin[d] = 2 * d;
  for (int t = 0; t < 2 * dw; ++t) {
    index[t] = t;
    weight[t] = 0.5f;
  }
  weight[2 * 13] = 0.25f;
  weight[2 * 13 + 1] = 0.75f;
  const ResampleAxis varied{sw, dw, begin.data(), index.data(), weight.data()};
  std::vector<int> begin1 = begin, index1 = index;
  for (int d = 7; d <= dw; ++d) begin1[d] = 2 * d - 1;  // output 6 has only tap 12
  for (int t = 13; t < 2 * dw - 1; ++t) index1[t] = t + 1;
  const ResampleAxis lone{sw, dw, begin1.data(), index1.data(), weight.data()};
  const Axis y(9, 4);
  const Plane src = random_plane(sw, 9, &rng);
  for (Isa isa : vector_isas()) {
    EXPECT_TRUE(same_as_scalar(isa, src, varied, y.axis, 0.9f, "varied weights"));
    EXPECT_TRUE(same_as_scalar(isa, src, lone, y.axis, 0.9f, "lone tap"));
  }
}

TEST(ResampleKernels, PyramidApproximatedLevels) {
  // The level sizes the AcfInria pyramid of a 640x480 frame approximates (2^(-k/8) of its
  // 160x120, 80x60 and 40x30 exact levels, up and down), and the same ratios on row counts
  // around a vector's multiples.
  REQUIRE_VECTOR_ISA();
  std::mt19937 rng(14);
  struct Level {
    int sw, sh;
  };
  for (Isa isa : vector_isas())
    for (const Level& l : {Level{160, 120}, Level{80, 60}, Level{40, 30}, Level{160, 7}, Level{80, 9}, Level{40, 15}}) {
      const Plane src = random_plane(l.sw, l.sh, &rng);
      for (int k = -4; k <= 8; ++k) {
        const double s = std::pow(2.0, -k / 8.0);
        const int dw = std::max(1, static_cast<int>(std::lround(l.sw * s)));
        const int dh = std::max(1, static_cast<int>(std::lround(l.sh * s)));
        EXPECT_TRUE(resample_ok(isa, src, dw, dh, static_cast<float>(std::pow(s, 0.11)), "level " + std::to_string(k)));
      }
    }
}

struct Shape {
  int sw, sh, dw, dh;
};

void expect_shapes(std::initializer_list<Shape> shapes, unsigned seed, float ratio, const std::string& what) {
  std::mt19937 rng(seed);
  for (Isa isa : vector_isas())
    for (const Shape& c : shapes) {
      const Plane src = random_plane(c.sw, c.sh, &rng);
      EXPECT_TRUE(resample_ok(isa, src, c.dw, c.dh, ratio, what));
    }
}

TEST(ResampleKernels, SingleRowsColumnsAndNarrowPlanes) {
  REQUIRE_VECTOR_ISA();
  expect_shapes({{1, 1, 1, 1},
                 {1, 9, 1, 4},
                 {9, 1, 4, 1},
                 {1, 17, 1, 40},
                 {17, 1, 40, 1},
                 {1, 5, 3, 5},
                 {5, 1, 5, 3},
                 {3, 3, 7, 7},
                 {7, 7, 3, 3},
                 {8, 8, 8, 8},
                 {4, 33, 3, 31},
                 {33, 4, 31, 3},
                 {6, 6, 12, 12},
                 {9, 9, 2, 2},
                 {640, 1, 320, 1},
                 {1, 480, 1, 240},
                 {300, 2, 37, 1},
                 {2, 300, 1, 37}},
                15, 0.87f, "narrow");
}

TEST(ResampleKernels, EnlargementsAndWideRows) {
  // Octave up (2x, 4x), mild enlargements, a row wider than one window of the row pass
  // with enough outputs to overflow its padded tap table, and a large shrink.
  REQUIRE_VECTOR_ISA();
  expect_shapes({{160, 9, 320, 18},
                 {80, 6, 320, 24},
                 {80, 13, 104, 17},
                 {40, 11, 52, 14},
                 {700, 9, 2800, 5},
                 {1500, 5, 1499, 4},
                 {1100, 6, 3, 2}},
                16, 1.f, "enlarge/wide");
}

TEST(ResampleKernels, InPlaceShrinkMatchesScalar) {
  // dst over src (same storage and stride): the scalar kernel reads every input row before
  // writing an output, so the vector schedule must too.
  REQUIRE_VECTOR_ISA();
  std::mt19937 rng(17);
  for (Isa isa : vector_isas())
    for (const Shape& c : {Shape{64, 40, 32, 20}, Shape{50, 30, 43, 26}}) {
      const int sw = c.sw, sh = c.sh, dw = c.dw, dh = c.dh;
      const Axis x(sw, dw), y(sh, dh);
      const Plane src = random_plane(sw, sh, &rng);
      Plane ref = src, got = src;
      std::vector<float> scratch(resample_scratch_floats(x.axis, y.axis));
      channel_kernels_for(Isa::Scalar)
          .resample(ref.data(), ref.stride, ref.data(), ref.stride, x.axis, y.axis, 1.f, scratch.data());
      channel_kernels_for(isa).resample(got.data(), got.stride, got.data(), got.stride, x.axis, y.axis, 1.f,
                                        scratch.data());
      for (std::size_t i = 0; i < ref.storage.size(); ++i)
        ASSERT_EQ(bits(ref.storage[i]), bits(got.storage[i])) << isa_name(isa) << " in place, element " << i;
    }
}

TEST(ResampleKernels, EveryScaleFromHalfToOneOnAwkwardWidths) {
  // The permute row pass cuts an axis into groups of up to 16 outputs reading at most 32
  // samples: widths around multiples of 16 and 32, a last group of one output, scales where
  // groups shrink below 16 (just above 1/2), and the exact halving next to them.
  REQUIRE_VECTOR_ISA();
  std::mt19937 rng(18);
  for (Isa isa : vector_isas())
    for (int sw : {2, 5, 15, 16, 17, 31, 32, 33, 47, 63, 65, 100, 161, 320, 538}) {
      const Plane src = random_plane(sw, 19, &rng);
      for (double s : {0.5, 0.51, 0.53, 0.55, 0.58, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9, 0.93, 0.97, 1.0}) {
        const int dw = std::max(1, static_cast<int>(std::lround(sw * s)));
        const int dh = std::max(1, static_cast<int>(std::lround(19 * s)));
        EXPECT_TRUE(resample_ok(isa, src, dw, dh, 0.93f, "scale " + std::to_string(s)));
      }
    }
}

TEST(ResampleKernels, InfinitiesAndNaNsPropagateAsInScalar) {
  // A lane whose output has fewer taps than its group must not add a zero-weight product:
  // 0 * inf is NaN where the scalar kernel gives an infinity or a finite sum. Infinities of
  // both signs, NaNs of both signs and -0 at every position of the level-sized rows; where
  // the scalar output is NaN the vector one must be a NaN too (see Match).
  REQUIRE_VECTOR_ISA();
  std::mt19937 rng(19);
  const float inf = std::numeric_limits<float>::infinity();
  float nan_a, nan_b;
  const std::uint32_t payload_a = 0x7fc00123u, payload_b = 0xffc00456u;
  std::memcpy(&nan_a, &payload_a, sizeof nan_a);
  std::memcpy(&nan_b, &payload_b, sizeof nan_b);
  const float specials[] = {inf, -inf, nan_a, nan_b, -0.0f};
  struct Level {
    int sw, sh, dw, dh;
  };
  for (Isa isa : vector_isas())
    for (const Level& l : {Level{160, 12, 147, 11}, Level{160, 12, 113, 9}, Level{80, 10, 104, 13}, Level{40, 9, 33, 7},
                           Level{37, 9, 20, 5}}) {
      Plane src = random_plane(l.sw, l.sh, &rng);
      std::uniform_int_distribution<int> pick(0, 4);
      for (int y = 0; y < l.sh; ++y)
        for (int x = (y * 3) % 7; x < l.sw; x += 7) src.at(x, y) = specials[pick(rng)];
      EXPECT_TRUE(resample_ok(isa, src, l.dw, l.dh, 0.95f, "inf/NaN", Match::kBitsAnyNaN));
    }
}

TEST(ResampleKernels, AxesThePermutePassRefuses) {
  // The permute plan refuses outputs with more than kPermuteMaxTaps taps (a shrink to 1/5),
  // rows with more groups or tap positions than it holds, and taps that read out of order:
  // the kernels then take the transposed schedule, equally exact. It still takes shrinks to
  // about 1/3 (up to 4 taps), and an axis whose outputs run backwards, in groups of one.
  REQUIRE_VECTOR_ISA();
  struct Verdict {
    int src, dst;
    bool planned;
  };
  for (const Verdict& v : {Verdict{100, 20, false}, Verdict{3000, 2900, false}, Verdict{2600, 1700, false},
                           Verdict{100, 30, true}, Verdict{160, 70, true}})
    for (int lanes : {8, 16}) {
      ResamplePermutePlan plan;
      EXPECT_EQ(plan_resample_permute(Axis(v.src, v.dst).axis, lanes, &plan), v.planned)
          << v.src << " -> " << v.dst << ", " << lanes << " lanes";
    }
  expect_shapes({{100, 9, 20, 4}, {100, 9, 30, 4}, {160, 7, 70, 3}, {3000, 3, 2900, 2}, {2600, 2, 1700, 2}}, 20, 0.9f,
                "refused or wide");
  std::mt19937 rng(21);
  const int dw = 40, sw = 60;
  const Axis base(sw, dw);
  std::vector<int> begin = base.begin, index = base.index;
  std::vector<float> weight = base.weight;
  const int t = begin[17];
  if (begin[18] - t >= 2) std::swap(index[t], index[t + 1]);  // output 17 reads its two first samples backwards
  const ResampleAxis unordered_taps{sw, dw, begin.data(), index.data(), weight.data()};
  std::vector<int> rbegin(dw + 1), rindex(dw);
  std::vector<float> rweight(dw, 0.75f);
  for (int d = 0; d <= dw; ++d) rbegin[d] = d;
  for (int d = 0; d < dw; ++d) rindex[d] = sw - 1 - d;  // a mirror image: outputs run backwards
  const ResampleAxis mirrored{sw, dw, rbegin.data(), rindex.data(), rweight.data()};
  ResamplePermutePlan plan;
  EXPECT_FALSE(plan_resample_permute(unordered_taps, 16, &plan));
  ASSERT_TRUE(plan_resample_permute(mirrored, 16, &plan));
  EXPECT_EQ(plan.groups, dw);
  const Axis y(11, 8);
  const Plane src = random_plane(sw, 11, &rng);
  for (Isa isa : vector_isas()) {
    EXPECT_TRUE(same_as_scalar(isa, src, unordered_taps, y.axis, 0.9f, "taps out of order"));
    EXPECT_TRUE(same_as_scalar(isa, src, mirrored, y.axis, 0.9f, "mirrored axis"));
  }
}

// Sources that end exactly at the last sample of their last row (no slack after it, unlike
// Plane): a row pass that loads its window past a row end shows under ASan.
TEST(ResampleKernels, SourceEndingAtItsLastSample) {
  REQUIRE_VECTOR_ISA();
  std::mt19937 rng(23);
  std::uniform_real_distribution<float> value(-1.0f, 1.0f);
  for (const Shape& c : {Shape{160, 120, 147, 110}, Shape{160, 120, 113, 85}, Shape{80, 60, 61, 46},
                         Shape{40, 30, 33, 25}, Shape{37, 5, 31, 4}, Shape{17, 3, 16, 3}})
    for (int extra : {0, 3}) {  // row stride: the width, or 3 more
      const std::ptrdiff_t stride = c.sw + extra;
      std::vector<float> src(static_cast<std::size_t>(stride) * (c.sh - 1) + c.sw);
      for (float& v : src) v = value(rng);
      const Axis x(c.sw, c.dw), y(c.sh, c.dh);
      std::vector<float> scratch(resample_scratch_floats(x.axis, y.axis));
      std::vector<float> ref(static_cast<std::size_t>(c.dw) * c.dh), got(ref.size());
      channel_kernels_for(Isa::Scalar)
          .resample(src.data(), stride, ref.data(), c.dw, x.axis, y.axis, 0.9f, scratch.data());
      for (Isa isa : vector_isas()) {
        std::fill(got.begin(), got.end(), kSentinel);
        channel_kernels_for(isa).resample(src.data(), stride, got.data(), c.dw, x.axis, y.axis, 0.9f, scratch.data());
        for (std::size_t i = 0; i < ref.size(); ++i)
          ASSERT_EQ(bits(ref[i]), bits(got[i])) << isa_name(isa) << " " << c.sw << "x" << c.sh << " -> " << c.dw << "x"
                                                << c.dh << " stride " << stride << " element " << i;
      }
    }
}

TEST(ResampleKernels, InPlaceAtTheLevelScales) {
  // dst over src at the approximated-level scales (the permute row pass reads every input
  // row before the first output is written, as the scalar kernel does).
  REQUIRE_VECTOR_ISA();
  std::mt19937 rng(22);
  for (Isa isa : vector_isas())
    for (const Shape& c :
         {Shape{160, 120, 147, 110}, Shape{160, 40, 113, 29}, Shape{80, 30, 61, 23}, Shape{40, 30, 33, 25}}) {
      const Axis x(c.sw, c.dw), y(c.sh, c.dh);
      const Plane src = random_plane(c.sw, c.sh, &rng);
      Plane ref = src, got = src;
      std::vector<float> scratch(resample_scratch_floats(x.axis, y.axis));
      channel_kernels_for(Isa::Scalar)
          .resample(ref.data(), ref.stride, ref.data(), ref.stride, x.axis, y.axis, 0.9f, scratch.data());
      channel_kernels_for(isa).resample(got.data(), got.stride, got.data(), got.stride, x.axis, y.axis, 0.9f,
                                        scratch.data());
      for (std::size_t i = 0; i < ref.storage.size(); ++i)
        ASSERT_EQ(bits(ref.storage[i]), bits(got.storage[i])) << isa_name(isa) << " in place, element " << i;
    }
}

TEST(ResamplePermutePlan, TakesEveryPyramidScaleAndReproducesItsTaps) {
  // Every scale from 1/2 (exclusive: exact halvings take another path) to 2 on the widths
  // of the pyramid's exact levels must be planned (else the fast path is silently lost), for
  // AVX-512's 16 lanes and AVX2's 8, in groups of consecutive outputs whose windows fit two
  // registers, with the axis' taps.
  for (int lanes : {8, 16})
    for (int sw : {40, 80, 160, 320, 640})
      for (int k = -8; k <= 7; ++k) {
        const int dw = static_cast<int>(std::lround(sw * std::pow(2.0, -k / 8.0)));
        if (dw > lanes * ResamplePermutePlan::kMaxGroups) continue;  // more groups than a plan holds, by design
        const std::string what = std::to_string(lanes) + " lanes, " + std::to_string(sw) + " -> " + std::to_string(dw);
        const Axis x(sw, dw);
        ResamplePermutePlan plan;
        ASSERT_TRUE(plan_resample_permute(x.axis, lanes, &plan)) << what;
        int d = 0;
        for (int i = 0; i < plan.groups; ++i) {
          const ResamplePermuteGroup& g = plan.group[i];
          ASSERT_EQ(g.d_begin, d);
          ASSERT_GE(g.count, 1);
          ASSERT_LE(g.count, lanes);
          ASSERT_LE(g.window_len, 2 * lanes);
          for (int k = 0; k < g.count; ++k, ++d) {
            const int first = x.axis.begin[d], n = x.axis.begin[d + 1] - first;
            for (int t = 0; t < g.taps; ++t) {
              const ResamplePermuteTap& tap = plan.tap[g.first_tap + t];
              const bool has = (g.tap_lanes[t] >> k) & 1u;
              ASSERT_EQ(has, t < n) << what << " output " << d << " tap " << t;
              if (!has) continue;
              ASSERT_EQ(g.base + tap.index[k], x.axis.index[first + t]) << what;
              ASSERT_LT(tap.index[k], g.window_len) << what;
              ASSERT_EQ(bits(tap.weight[k]), bits(x.axis.weight[first + t])) << what;
            }
          }
        }
        ASSERT_EQ(d, dw) << what;
      }
}

#if defined(UBD_HAVE_AVX2)
// The plan fields the permute row pass reads (lanes of them), equal between two plans.
::testing::AssertionResult same_plans(const ResamplePermutePlan& a, const ResamplePermutePlan& b, int lanes) {
  if (a.groups != b.groups) return ::testing::AssertionFailure() << "groups " << a.groups << " vs " << b.groups;
  for (int i = 0; i < a.groups; ++i) {
    const ResamplePermuteGroup &g = a.group[i], &h = b.group[i];
    if (g.d_begin != h.d_begin || g.count != h.count || g.base != h.base || g.window_len != h.window_len ||
        g.taps != h.taps || g.first_tap != h.first_tap)
      return ::testing::AssertionFailure() << "group " << i;
    for (int t = 0; t < g.taps; ++t) {
      if (g.tap_lanes[t] != h.tap_lanes[t])
        return ::testing::AssertionFailure() << "group " << i << " lanes of tap " << t;
      const ResamplePermuteTap &p = a.tap[g.first_tap + t], &q = b.tap[h.first_tap + t];
      for (int k = 0; k < lanes; ++k)
        if (p.index[k] != q.index[k] || bits(p.weight[k]) != bits(q.weight[k]))
          return ::testing::AssertionFailure() << "group " << i << " tap " << t << " lane " << k;
    }
  }
  return ::testing::AssertionSuccess();
}
#endif

#if defined(UBD_HAVE_AVX2)  // only the x86 vector planners use them
// Axes for the vector planners: every scale on many widths, and two that only look usable.
void for_each_planner_axis(const std::function<void(const ResampleAxis&, const std::string&)>& check) {
  for (int sw : {1, 2, 7, 16, 17, 33, 40, 80, 100, 160, 161, 320, 538, 640, 2000, 3000})
    for (double s : {0.3, 0.45, 0.5, 0.51, 0.55, 0.6, 0.7, 0.8, 0.9, 0.95, 1.0, 1.2, 1.5, 2.0, 4.0}) {
      const int dw = std::max(1, static_cast<int>(std::lround(sw * s)));
      check(Axis(sw, dw).axis, std::to_string(sw) + " -> " + std::to_string(dw));
    }
  const int dw = 40, sw = 60;
  std::vector<int> rbegin(dw + 1), rindex(dw);
  std::vector<float> rweight(dw, 0.75f);
  for (int d = 0; d <= dw; ++d) rbegin[d] = d;
  for (int d = 0; d < dw; ++d) rindex[d] = sw - 1 - d;
  check(ResampleAxis{sw, dw, rbegin.data(), rindex.data(), rweight.data()}, "mirrored");
  Axis swapped(sw, dw);
  const int t = swapped.begin[17];
  std::swap(swapped.index[t], swapped.index[t + 1]);
  check(swapped.axis, "taps out of order");
}
#endif

TEST(ResamplePermutePlan, VectorPlannersBuildTheScalarPlan) {
#if defined(UBD_HAVE_AVX2)
  struct Planner {
    Isa isa;
    int lanes;
    bool (*plan)(const ResampleAxis&, ResamplePermutePlan*);
  };
  const Planner planners[] = {{Isa::Avx2, 8, avx2::plan_resample_permute},
                              {Isa::Avx512, 16, avx512::plan_resample_permute}};
  for (const Planner& p : planners) {
    if (!isa_available(p.isa)) continue;
    for_each_planner_axis([&](const ResampleAxis& x, const std::string& what) {
      ResamplePermutePlan want, got;
      const bool ok = plan_resample_permute(x, p.lanes, &want);
      ASSERT_EQ(p.plan(x, &got), ok) << isa_name(p.isa) << " " << what;
      if (ok) {
        EXPECT_TRUE(same_plans(want, got, p.lanes)) << isa_name(p.isa) << " " << what;
      }
    });
  }
#else
  GTEST_SKIP() << "no x86 vector kernels compiled in";
#endif
}

}  // namespace
}  // namespace ubd
