// Every level of the pyramid, padded borders included, BIT FOR BIT the same on every ISA as
// on the scalar kernels: the approximated levels go through the fused level pass
// (ChannelKernels::resample_smooth) on the ISAs that have one and through its composition on
// the others, and both must give the scalar pyramid. Frames: the checked-in 640x480 image
// and an odd-sized crop of it (levels whose widths are no multiple of a vector), with the
// default post-smoothing radius (1: the fused pass) and radius 2 (the composition), and
// the other colour modes with LBP on (the grey, LBP and grey-gradient kernels inside a
// pyramid), and the most channels a configuration has (37, one level-pass call per level).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "engine/channels/pyramid.h"
#include "simd/isa.h"
#include "tests/support/isa_under_test.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

using Frame = test::RgbImage;

// One pyramid's levels, copied out (the next ISA's pyramid reuses nothing of it).
struct Levels {
  std::vector<std::vector<float>> planes;
  std::vector<bool> exact;
};

Levels pyramid_levels(Isa isa, const ChannelConfig& c, const Frame& f) {
  EXPECT_TRUE(force_isa(isa));
  std::vector<std::uint8_t> memory(Pyramid::arena_bytes(c, PyramidConfig{}, f.width, f.height), 0xFF);
  Arena arena(memory.data(), memory.size());
  Pyramid pyramid;
  EXPECT_EQ(pyramid.init(c, PyramidConfig{}, f.width, f.height, arena), Status::kOk);
  EXPECT_EQ(pyramid.compute(f.view()), Status::kOk);
  Levels out;
  for (int i = 0; i < pyramid.level_count(); ++i) {
    const ConstChannelPlanes& p = pyramid.level(i).channels;
    out.planes.emplace_back(p.data, p.data + p.channel_stride * static_cast<std::size_t>(p.channels));
    out.exact.push_back(pyramid.level(i).exact);
  }
  return out;
}

void expect_every_isa_equals_scalar(const ChannelConfig& c, const Frame& f, const std::string& what) {
  const test::RestoreIsa restore;
  const Levels want = pyramid_levels(Isa::Scalar, c, f);
  ASSERT_GT(want.planes.size(), 1u) << what;
  for (Isa isa : test::available_vector_isas()) {
    const Levels got = pyramid_levels(isa, c, f);
    ASSERT_EQ(got.planes.size(), want.planes.size()) << what << " " << isa_name(isa);
    for (std::size_t i = 0; i < want.planes.size(); ++i) {
      ASSERT_EQ(got.planes[i].size(), want.planes[i].size()) << what << " " << isa_name(isa) << " level " << i;
      EXPECT_EQ(std::memcmp(got.planes[i].data(), want.planes[i].data(), want.planes[i].size() * sizeof(float)), 0)
          << what << " " << isa_name(isa) << " level " << i << (want.exact[i] ? " (exact)" : " (approximated)");
    }
  }
}

// One frame and channel configuration of the comparison; `name` names the gtest case.
struct EqualityCase {
  const char* name;
  ChannelConfig config;
  int channels;  // the configuration's channel count, checked before the comparison
  int width, height;
  const char* what;
};

ChannelConfig with_post_smooth_radius(int radius) {
  ChannelConfig c;
  c.post_smooth_radius = radius;
  return c;
}

ChannelConfig with_lbp(ColorMode color, int orient_bins = ChannelConfig{}.orient_bins) {
  ChannelConfig c;
  c.color = color;
  c.orient_bins = orient_bins;
  c.lbp = true;
  return c;
}

const EqualityCase kCases[] = {
    {"SampleFrame", ChannelConfig{}, 10, 640, 480, "640x480"},
    {"OddSizedFrame", ChannelConfig{}, 10, 333, 251, "333x251"},
    {"PostSmoothingRadius2", with_post_smooth_radius(2), 10, 333, 251, "333x251, radius 2"},
    {"LuvWithLbp", with_lbp(ColorMode::kLuv), 11, 333, 251, "333x251, LUV + LBP"},  // L, U, V, M, H0..H5, LBP
    {"GrayWithLbp", with_lbp(ColorMode::kGray), 9, 333, 251, "333x251, grey + LBP"},
    // No colour channels: the gradients of the grey plane.
    {"GradientsOnGreyWithLbp", with_lbp(ColorMode::kNone), 8, 333, 251, "333x251, no colour + LBP"},
    // All in one level-pass call.
    {"TheMostChannels", with_lbp(ColorMode::kLuv, ChannelConfig::kMaxOrientBins), ChannelConfig::kMaxChannels, 333, 251,
     "333x251, 37 channels"},
};

class PyramidIsaEquality : public ::testing::TestWithParam<EqualityCase> {};

TEST_P(PyramidIsaEquality, EveryIsaEqualsScalar) {
  if (test::available_vector_isas().empty()) GTEST_SKIP() << "only the scalar channel kernels are compiled in";
  const EqualityCase& c = GetParam();
  ASSERT_EQ(c.config.channel_count(), c.channels);
  expect_every_isa_equals_scalar(c.config, test::sample_crop(c.width, c.height), c.what);
}

INSTANTIATE_TEST_SUITE_P(Cases, PyramidIsaEquality, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<EqualityCase>& info) { return info.param.name; });

}  // namespace
}  // namespace ubd
