// The AVX-512 exact 2:1 resample (simd/resample/resample_half_avx512.h) against the scalar
// specification, bit for bit: every output width 1..40 (whole vectors, a masked tail, only a
// tail) on heights 1..9, with row strides that are no multiple of a vector, sources and
// outputs that end exactly at their last sample (GCC's ASan does not instrument masked
// AVX-512 loads and stores, so it would not report one past a plane end: these cases rest
// on the masks, and on the sentinels for stores), nothing written between output rows; the
// pyramid's octave sizes; and the calls
// it must leave to the general kernel (one axis not halved, overlapping planes), where it
// writes nothing and the AVX-512 table's resample still matches scalar.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "simd/channel_kernels.h"
#include "simd/isa.h"
#include "simd/resample/resample_axis_checks.h"
#if defined(UBD_HAVE_AVX512)
#include "simd/resample/resample_half_avx512.h"
#endif
#include "tests/support/isa_under_test.h"
#include "tests/support/resample_axis.h"

namespace ubd {
namespace {

#if defined(UBD_HAVE_AVX512)

constexpr float kSentinel = -12345.5f;

std::uint32_t bits(float f) { return test::float_bits(f); }

using resample_vector::plane_floats;  // floats from a plane's first sample to its last
using test::Axis;

// Values in [-1, 1] with zeros of both signs and infinities of both signs mixed in. A sum of
// opposite infinities gives the same default NaN in any operand order, so the outputs stay
// comparable bit for bit.
std::vector<float> random_samples(std::size_t n, std::mt19937* rng) {
  const float inf = std::numeric_limits<float>::infinity();
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  std::uniform_int_distribution<int> pick(0, 39);
  std::vector<float> v(n);
  for (float& f : v) {
    const int k = pick(*rng);
    f = k == 0 ? -0.0f : k == 1 ? 0.0f : k == 2 ? inf : k == 3 ? -inf : u(*rng);
  }
  return v;
}

struct Case {
  int dw, dh;
  std::ptrdiff_t src_stride, dst_stride;
  float ratio;
};

std::string describe(const Case& c) {
  return std::to_string(2 * c.dw) + "x" + std::to_string(2 * c.dh) + " -> " + std::to_string(c.dw) + "x" +
         std::to_string(c.dh) + ", strides " + std::to_string(c.src_stride) + "/" + std::to_string(c.dst_stride);
}

// resample_half and the AVX-512 table's resample each against scalar: taken, equal bits in
// every output, sentinels between output rows untouched.
::testing::AssertionResult halves_as_scalar(const Case& c, std::mt19937* rng) {
  const Axis x(2 * c.dw, c.dw), y(2 * c.dh, c.dh);
  const std::vector<float> src = random_samples(plane_floats(c.src_stride, 2 * c.dw, 2 * c.dh), rng);
  const std::size_t dst_floats = plane_floats(c.dst_stride, c.dw, c.dh);
  std::vector<float> scratch(resample_scratch_floats(x.axis, y.axis));
  std::vector<float> ref(dst_floats, kSentinel), half(dst_floats, kSentinel), table(dst_floats, kSentinel);
  channel_kernels_for(Isa::Scalar)
      .resample(src.data(), c.src_stride, ref.data(), c.dst_stride, x.axis, y.axis, c.ratio, scratch.data());
  if (!avx512::resample_half(src.data(), c.src_stride, half.data(), c.dst_stride, x.axis, y.axis, c.ratio))
    return ::testing::AssertionFailure() << describe(c) << ": not taken";
  channel_kernels_for(Isa::Avx512)
      .resample(src.data(), c.src_stride, table.data(), c.dst_stride, x.axis, y.axis, c.ratio, scratch.data());
  for (std::size_t i = 0; i < dst_floats; ++i) {
    if (bits(ref[i]) != bits(half[i]))
      return ::testing::AssertionFailure()
             << describe(c) << ": element " << i << " scalar " << ref[i] << " half " << half[i];
    if (bits(ref[i]) != bits(table[i]))
      return ::testing::AssertionFailure()
             << describe(c) << ": element " << i << " scalar " << ref[i] << " table " << table[i];
  }
  return ::testing::AssertionSuccess();
}

#define REQUIRE_AVX512() \
  if (!isa_available(Isa::Avx512)) GTEST_SKIP() << "AVX-512 not supported by this CPU"

TEST(ResampleHalfAvx512, EveryNarrowWidthHeightAndStride) {
  REQUIRE_AVX512();
  std::mt19937 rng(31);
  const float pyramid_ratio = 1.0f / static_cast<float>(1 + 1e-6);
  for (int dw = 1; dw <= 40; ++dw)
    for (int dh = 1; dh <= 9; ++dh)
      for (int src_extra : {0, 1, 7})
        for (int dst_extra : {0, 5}) {
          const Case c{dw, dh, 2 * dw + src_extra, dw + dst_extra, (dw + dh) % 2 ? 1.f : pyramid_ratio};
          EXPECT_TRUE(halves_as_scalar(c, &rng));
        }
}

TEST(ResampleHalfAvx512, PyramidOctaveSizes) {
  // 640x480 -> 320x240 and the octaves below it, plus odd output widths around them.
  REQUIRE_AVX512();
  std::mt19937 rng(32);
  for (const Case& c : {Case{320, 240, 640, 320, 1.f}, Case{160, 120, 320, 160, 0.93f}, Case{80, 60, 160, 80, 1.f},
                        Case{40, 30, 80, 40, 1.f}, Case{333, 17, 671, 341, 0.87f}, Case{161, 9, 331, 161, 1.f},
                        Case{47, 5, 94, 53, 1.f}})
    EXPECT_TRUE(halves_as_scalar(c, &rng));
}

// resample_half refuses (returns false, writes nothing), and the table's resample, which
// then takes its general path, matches scalar. dst_offset: where dst starts in the
// shared storage, which holds the source from its start.
::testing::AssertionResult left_to_general_kernel(int sw, int sh, int dw, int dh, std::ptrdiff_t dst_offset,
                                                  const std::string& what, std::mt19937* rng) {
  const Axis x(sw, dw), y(sh, dh);
  const std::ptrdiff_t src_stride = sw + 3, dst_stride = dw + 3;
  const std::size_t src_floats = plane_floats(src_stride, sw, sh);
  const std::size_t floats = std::max(src_floats, dst_offset + plane_floats(dst_stride, dw, dh));
  std::vector<float> ref(floats, kSentinel);
  const std::vector<float> samples = random_samples(src_floats, rng);
  std::copy(samples.begin(), samples.end(), ref.begin());
  std::vector<float> half = ref, table = ref;
  std::vector<float> scratch(resample_scratch_floats(x.axis, y.axis));
  if (avx512::resample_half(half.data(), src_stride, half.data() + dst_offset, dst_stride, x.axis, y.axis, 0.9f))
    return ::testing::AssertionFailure() << what << ": taken";
  for (std::size_t i = 0; i < floats; ++i)
    if (bits(half[i]) != bits(ref[i])) return ::testing::AssertionFailure() << what << ": wrote element " << i;
  channel_kernels_for(Isa::Scalar)
      .resample(ref.data(), src_stride, ref.data() + dst_offset, dst_stride, x.axis, y.axis, 0.9f, scratch.data());
  channel_kernels_for(Isa::Avx512)
      .resample(table.data(), src_stride, table.data() + dst_offset, dst_stride, x.axis, y.axis, 0.9f, scratch.data());
  for (std::size_t i = 0; i < floats; ++i)
    if (bits(table[i]) != bits(ref[i]))
      return ::testing::AssertionFailure()
             << what << ": table element " << i << " scalar " << ref[i] << " avx512 " << table[i];
  return ::testing::AssertionSuccess();
}

TEST(ResampleHalfAvx512, LeavesOtherAxesAndOverlapsToTheGeneralKernel) {
  REQUIRE_AVX512();
  std::mt19937 rng(33);
  const std::ptrdiff_t apart = 1 << 16;  // far past the source: no overlap
  EXPECT_TRUE(left_to_general_kernel(64, 19, 32, 9, apart, "width halved, height 19 -> 9", &rng));
  EXPECT_TRUE(left_to_general_kernel(65, 18, 32, 9, apart, "height halved, width 65 -> 32", &rng));
  EXPECT_TRUE(left_to_general_kernel(64, 18, 40, 9, apart, "height halved, width 64 -> 40", &rng));
  EXPECT_TRUE(left_to_general_kernel(64, 18, 32, 9, 0, "in place", &rng));
  EXPECT_TRUE(left_to_general_kernel(64, 18, 32, 9, 17 * 67 + 20, "dst starting inside the last source row", &rng));
  EXPECT_TRUE(left_to_general_kernel(64, 18, 32, 9, 67 * 9, "dst starting halfway down the source", &rng));
}

TEST(ResampleHalfAvx512, RefusesHalvingShapedAxesWithVaryingWeights) {
  // Taps 2d and 2d + 1 everywhere, but one output weighted differently: no exact halving.
  REQUIRE_AVX512();
  const int dw = 21, sw = 2 * dw;
  std::vector<int> begin(dw + 1), index(2 * dw);
  std::vector<float> weight(2 * dw, 0.5f);
  for (int d = 0; d <= dw; ++d) begin[d] = 2 * d;
  for (int t = 0; t < 2 * dw; ++t) index[t] = t;
  weight[2 * 13] = 0.25f;
  weight[2 * 13 + 1] = 0.75f;
  const ResampleAxis varied{sw, dw, begin.data(), index.data(), weight.data()};
  const Axis halved(sw, dw), rows(8, 4);
  std::vector<float> src(static_cast<std::size_t>(sw) * 8, 1.f), dst(static_cast<std::size_t>(dw) * 4, kSentinel);
  EXPECT_FALSE(avx512::resample_half(src.data(), sw, dst.data(), dw, varied, rows.axis, 1.f));
  EXPECT_FALSE(avx512::resample_half(src.data(), sw, dst.data(), dw, halved.axis, Axis(8, 3).axis, 1.f));
  for (float v : dst) EXPECT_EQ(bits(v), bits(kSentinel));
  EXPECT_TRUE(avx512::resample_half(src.data(), sw, dst.data(), dw, halved.axis, rows.axis, 1.f));
}

#else

TEST(ResampleHalfAvx512, NotCompiledIn) { GTEST_SKIP() << "no AVX-512 kernels in this build"; }

#endif

}  // namespace
}  // namespace ubd
