// ChannelComputer runs its full-resolution stages in horizontal strips (each stage widened
// by the halo rows its successor's filter reads). This test holds it to the straightforward
// whole-frame computation with the scalar kernels (every kernel on whole planes, as
// chnsCompute orders them): the aggregated channels must be equal BIT FOR BIT, for several
// channel configurations, for frames of one strip, of many strips and of awkward heights, on
// every ISA this CPU runs.
// The pyramid computes its exact levels through ChannelComputer, so this is what keeps the
// pyramid identical as well (its golden test checks it against the toolbox).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "engine/channels/channels.h"
#include "simd/channel_kernels.h"
#include "simd/isa.h"
#include "tests/support/isa_under_test.h"
#include "tests/support/test_data.h"
#include "tests/unit/pyramid_whole_frame.h"

namespace ubd {
namespace {

using test::RestoreIsa;

struct NamedConfig {
  std::string name;
  ChannelConfig config;
};

std::vector<NamedConfig> configs() {
  std::vector<NamedConfig> list;
  list.push_back({"luv_mag_hist", ChannelConfig{}});
  ChannelConfig c;
  c.lbp = true;
  list.push_back({"luv_mag_hist_lbp", c});
  c = ChannelConfig{};
  c.color = ColorMode::kGray;
  c.lbp = true;
  list.push_back({"gray_mag_hist_lbp", c});
  c = ChannelConfig{};
  c.color = ColorMode::kNone;
  c.lbp = true;
  list.push_back({"none_grey_gradients_lbp", c});
  c = ChannelConfig{};
  c.pre_smooth_radius = 0;
  c.norm_radius = 0;
  list.push_back({"luv_unsmoothed_unnormalised", c});
  c = ChannelConfig{};
  c.shrink = 2;
  c.pre_smooth_radius = 2;
  c.norm_radius = 7;
  c.orient_bins = 4;
  list.push_back({"shrink2_wide_filters", c});
  c = ChannelConfig{};
  c.shrink = 8;
  c.grad_mag = false;
  list.push_back({"shrink8_hist_only", c});
  c = ChannelConfig{};
  c.grad_mag = false;
  c.orient_bins = 0;
  c.lbp = true;
  list.push_back({"luv_lbp_no_gradients", c});
  // Pre-smoothing wider than the normalisation's reach (its rows, not the gradients', set the
  // strip windows), smoothing without normalisation, and shrinks 1 and 3.
  c = ChannelConfig{};
  c.pre_smooth_radius = 9;
  c.norm_radius = 1;
  c.lbp = true;
  list.push_back({"wide_pre_smooth_narrow_norm", c});
  c = ChannelConfig{};
  c.pre_smooth_radius = 3;
  c.norm_radius = 0;
  list.push_back({"pre_smooth_without_norm", c});
  c = ChannelConfig{};
  c.shrink = 1;
  list.push_back({"shrink1", c});
  c = ChannelConfig{};
  c.shrink = 3;
  c.norm_radius = 12;
  list.push_back({"shrink3_wide_norm", c});
  return list;
}

test::RgbImage random_image(int width, int height, unsigned seed) {
  test::RgbImage img;
  img.width = width;
  img.height = height;
  img.pixels.resize(static_cast<std::size_t>(width) * height * 3);
  std::mt19937 rng(seed);
  // Smooth-ish content with noise, so that gradients and LBP codes vary.
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int k = 0; k < 3; ++k) {
        const int base = (x * (3 + k) + y * (5 - k)) % 256;
        img.pixels[(static_cast<std::size_t>(y) * width + x) * 3 + k] = static_cast<std::uint8_t>(
            (base + static_cast<int>(rng() % 64)) % 256);
      }
  return img;
}

void expect_strips_equal_whole_frame(const test::RgbImage& img, const std::string& what) {
  RestoreIsa restore;
  const ChannelKernels& spec = channel_kernels_for(Isa::Scalar);  // the reference's kernels
  for (const NamedConfig& nc : configs()) {
    const ChannelConfig& c = nc.config;
    if (img.width < c.shrink || img.height < c.shrink) continue;
    std::vector<std::uint8_t> buf(
        ChannelComputer::arena_bytes(c, img.width, img.height, ChannelComputer::Input::kConvertedOnly));
    Arena arena(buf.data(), buf.size());
    ChannelComputer chn;
    ASSERT_EQ(chn.init(c, img.width, img.height, arena, ChannelComputer::Input::kConvertedOnly), Status::kOk);
    for (Isa isa : kAllIsas) {
      if (!force_isa(isa)) continue;
      const test::Converted converted = test::convert(img.view(), c);
      const std::vector<float> expected = test::whole_frame_channels(spec, c, converted.view());
      ChannelPlanes got;
      ASSERT_EQ(chn.compute_converted(converted.view(), &got), Status::kOk);
      const std::size_t floats = got.channel_stride * static_cast<std::size_t>(got.channels);
      ASSERT_EQ(floats, expected.size()) << what << " " << nc.name;
      std::size_t differ = 0, first = 0;
      for (std::size_t i = 0; i < floats; ++i)
        if (std::memcmp(&got.data[i], &expected[i], sizeof(float)) != 0 && differ++ == 0) first = i;
      EXPECT_EQ(differ, 0u) << what << " " << nc.name << " on " << isa_name(isa) << ": first at float " << first
                            << " (channel " << first / got.channel_stride << ")";
    }
  }
}

TEST(PyramidStrips, RealFrameEqualsWholeFrameBitForBit) {
  test::RgbImage img;
  ASSERT_TRUE(test::read_ppm(test::data_path("golden/test640x480.ppm"), &img));
  expect_strips_equal_whole_frame(img, "640x480");
}

TEST(PyramidStrips, AwkwardSizesEqualWholeFrameBitForBit) {
  // One strip, two strips, many strips, heights and widths that are not multiples of the
  // strip or of shrink, thin frames whose windows reach both borders.
  const int sizes[][2] = {{4, 4},     {9, 7},     {37, 29},  {64, 69},  {100, 300},
                          {333, 143}, {257, 260}, {16, 517}, {641, 83}, {50, 131}};
  unsigned seed = 1;
  for (const auto& s : sizes) {
    const test::RgbImage img = random_image(s[0], s[1], seed++);
    expect_strips_equal_whole_frame(img, std::to_string(s[0]) + "x" + std::to_string(s[1]));
  }
}

}  // namespace
}  // namespace ubd
