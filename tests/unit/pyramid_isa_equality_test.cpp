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

struct Frame {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  ImageView view() const {
    return ImageView{rgb.data(), width, height, static_cast<std::ptrdiff_t>(width) * 3, PixelFormat::kRgb8};
  }
};

// The top-left w x h of the checked-in 640x480 image.
Frame crop_of_sample(int w, int h) {
  test::RgbImage img;
  EXPECT_TRUE(test::read_ppm(test::data_path("golden/test640x480.ppm"), &img));
  Frame f;
  f.width = w;
  f.height = h;
  f.rgb.resize(static_cast<std::size_t>(w) * h * 3);
  for (int y = 0; y < h && !img.pixels.empty(); ++y)
    std::memcpy(&f.rgb[static_cast<std::size_t>(y) * w * 3], &img.pixels[static_cast<std::size_t>(y) * img.width * 3],
                static_cast<std::size_t>(w) * 3);
  return f;
}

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

TEST(PyramidIsaEquality, SampleFrame) {
  if (test::available_vector_isas().empty()) GTEST_SKIP() << "only the scalar channel kernels are compiled in";
  expect_every_isa_equals_scalar(ChannelConfig{}, crop_of_sample(640, 480), "640x480");
}

TEST(PyramidIsaEquality, OddSizedFrame) {
  if (test::available_vector_isas().empty()) GTEST_SKIP() << "only the scalar channel kernels are compiled in";
  expect_every_isa_equals_scalar(ChannelConfig{}, crop_of_sample(333, 251), "333x251");
}

TEST(PyramidIsaEquality, PostSmoothingRadius2) {
  if (test::available_vector_isas().empty()) GTEST_SKIP() << "only the scalar channel kernels are compiled in";
  ChannelConfig c;
  c.post_smooth_radius = 2;
  expect_every_isa_equals_scalar(c, crop_of_sample(333, 251), "333x251, radius 2");
}

TEST(PyramidIsaEquality, LuvWithLbp) {
  if (test::available_vector_isas().empty()) GTEST_SKIP() << "only the scalar channel kernels are compiled in";
  ChannelConfig c;
  c.lbp = true;  // L, U, V, M, H0..H5, LBP: 11 channels
  expect_every_isa_equals_scalar(c, crop_of_sample(333, 251), "333x251, LUV + LBP");
}

TEST(PyramidIsaEquality, GrayWithLbp) {
  if (test::available_vector_isas().empty()) GTEST_SKIP() << "only the scalar channel kernels are compiled in";
  ChannelConfig c;
  c.color = ColorMode::kGray;
  c.lbp = true;
  expect_every_isa_equals_scalar(c, crop_of_sample(333, 251), "333x251, grey + LBP");
}

TEST(PyramidIsaEquality, GradientsOnGreyWithLbp) {
  if (test::available_vector_isas().empty()) GTEST_SKIP() << "only the scalar channel kernels are compiled in";
  ChannelConfig c;
  c.color = ColorMode::kNone;  // no colour channels: the gradients of the grey plane
  c.lbp = true;
  expect_every_isa_equals_scalar(c, crop_of_sample(333, 251), "333x251, no colour + LBP");
}

TEST(PyramidIsaEquality, TheMostChannels) {
  if (test::available_vector_isas().empty()) GTEST_SKIP() << "only the scalar channel kernels are compiled in";
  ChannelConfig c;
  c.orient_bins = ChannelConfig::kMaxOrientBins;
  c.lbp = true;
  ASSERT_EQ(c.channel_count(), ChannelConfig::kMaxChannels);  // all in one level-pass call
  expect_every_isa_equals_scalar(c, crop_of_sample(333, 251), "333x251, 37 channels");
}

}  // namespace
}  // namespace ubd
