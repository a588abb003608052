// Channel features against the toolbox's outputs (tests/golden, column-major Matlab arrays).
//
// chns_small/: every stage of chnsCompute on a 64x48 crop, checked stage by stage through
// the scalar kernels and then end to end through ChannelComputer. chns_640x480: the final
// (unpadded, not post-smoothed) channels of a full frame.
//
// The scalar kernels reproduce the reference's approximate reciprocal / rsqrt (see
// simd/channels/approx/reference_approx.cpp), so most stages agree to the bit. Measured maximum
// absolute errors (scalar path, x86-64):
//   LUV 0, smoothed LUV 6e-8, raw magnitude 0, orientation 0 (no pixel differs),
//   normalised magnitude 2.2e-4: our radius-5 triangle sum rounds differently from the
//   reference's running sums, and a last-bit change of S + c can move its approximate
//   reciprocal by one 12-bit step (2.4e-4 relative);
//   histograms 8.6e-6, final small-crop channels 1.4e-5;
//   final 640x480 channels 7.9e-5 (mean 2.5e-7).
// Asserted: the project's requirement (1e-3 on final channels) and tighter per-stage bounds
// a little above the measurements, to catch regressions. These run the reference arithmetic
// (simd/arithmetic.h), the default. The portable arithmetic (PortableFinalChannels*) gives every
// ISA the scalar channels bit for bit; against the golden ones (measured, 640x480): L, U, V
// within 2.3e-4 (the 1e-3 requirement holds), but M up to 0.012 and the histograms up to
// 0.067 (mean over all channels 9.4e-4): the toolbox's rcp/rsqrt are only good to ~4e-4
// relative and M / (S + 0.005) amplifies the difference in flat regions, and near-horizontal
// gradients move the acos-table orientation by up to 0.014 rad. Asserted: 1e-3 on the colour
// channels, regression guards a little above the measurements on the rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "engine/channels/channels.h"
#include "simd/channel_kernels.h"
#include "simd/channels/table/channel_scalar.h"
#include "simd/isa.h"
#include "tests/support/forced_isa_test.h"
#include "tests/support/in_arena.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

constexpr int kH = 64, kW = 48;  // chns_small input size
constexpr int kCellsH = 16, kCellsW = 12;

std::vector<float> golden(const char* name) {
  return test::read_floats(test::data_path(std::string("golden/chns_small/") + name));
}

// Input crop as interleaved RGB rows (the golden file is column-major H x W x 3 uint8).
std::vector<std::uint8_t> small_input_rgb() {
  const std::vector<std::uint8_t> cm = test::read_bytes(test::data_path("golden/chns_small/input_uint8.bin"));
  std::vector<std::uint8_t> rgb;
  if (cm.size() != static_cast<std::size_t>(kH * kW * 3)) return rgb;
  rgb.resize(cm.size());
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      for (int c = 0; c < 3; ++c) rgb[(y * kW + x) * 3 + c] = cm[y + x * kH + c * kH * kW];
  return rgb;
}

// Max |ours - golden| over an h x w x c stack of row-major planes (plane stride h*stride).
float max_error(const std::vector<float>& g, int h, int w, int channels, const float* ours, std::ptrdiff_t stride,
                std::size_t plane_stride) {
  float worst = 0;
  for (int k = 0; k < channels; ++k)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        worst = std::max(worst, std::fabs(ours[k * plane_stride + y * stride + x] - test::matlab_at(g, h, w, y, x, k)));
  return worst;
}

// Small-crop stages computed with the scalar kernels.
struct SmallStages {
  std::vector<float> luv, smooth, mag, ori, norm, hist;
  std::size_t plane = kH * kW;
};

SmallStages compute_small_stages(const std::vector<std::uint8_t>& rgb) {
  SmallStages s;
  const std::size_t plane = s.plane;
  s.luv.resize(3 * plane);
  s.smooth.resize(3 * plane);
  s.mag.resize(plane);
  s.ori.resize(plane);
  s.norm.resize(plane);
  s.hist.resize(6 * kCellsH * kCellsW);
  std::vector<float> scratch(conv_tri_scratch_floats(kW, kH));
  scalar::luv(rgb.data(), kW * 3, PixelLayout{3, 0, 1, 2}, kW, kH, &s.luv[0], &s.luv[plane], &s.luv[2 * plane], kW);
  for (int c = 0; c < 3; ++c)
    scalar::conv_tri(&s.luv[c * plane], kW, &s.smooth[c * plane], kW, kW, kH, 1, scratch.data());
  const float* planes[3] = {&s.smooth[0], &s.smooth[plane], &s.smooth[2 * plane]};
  scalar::grad_mag(planes, 3, kW, kW, kH, s.mag.data(), s.ori.data(), kW);
  s.norm = s.mag;
  std::vector<float> smoothed_mag(plane);
  scalar::conv_tri(s.mag.data(), kW, smoothed_mag.data(), kW, kW, kH, 5, scratch.data());
  scalar::grad_mag_norm(s.norm.data(), smoothed_mag.data(), kW, kW, kH, 0.005f);
  scalar::grad_hist(s.norm.data(), s.ori.data(), kW, kW, kH, 4, 6, s.hist.data(), kCellsW, kCellsH * kCellsW);
  return s;
}

class ChannelsGoldenSmall : public ::testing::Test {
 protected:
  void SetUp() override {
    rgb_ = small_input_rgb();
    ASSERT_EQ(rgb_.size(), static_cast<std::size_t>(kH * kW * 3)) << "missing tests/golden/chns_small";
    stages_ = compute_small_stages(rgb_);
  }
  // The small input's final channels through ChannelComputer in one arithmetic (the planes lie
  // in this fixture's arena).
  void compute_final_channels(Arithmetic arithmetic, ChannelPlanes* out) {
    ChannelConfig cfg;
    cfg.arithmetic = arithmetic;
    ASSERT_EQ(computer_.init(cfg, kW, kH), Status::kOk);
    const ImageView view{rgb_.data(), kW, kH, kW * 3, PixelFormat::kRgb8};
    ASSERT_EQ(computer_.compute(view, out), Status::kOk);
  }
  std::vector<std::uint8_t> rgb_;
  SmallStages stages_;
  test::InArena<ChannelComputer> computer_;
};

TEST_F(ChannelsGoldenSmall, Luv) {
  const float err = max_error(golden("luv.bin"), kH, kW, 3, stages_.luv.data(), kW, stages_.plane);
  std::printf("luv max error %.3g\n", err);
  EXPECT_EQ(err, 0.0f);
}

TEST_F(ChannelsGoldenSmall, SmoothedLuv) {
  const float err = max_error(golden("luv_convTri1.bin"), kH, kW, 3, stages_.smooth.data(), kW, stages_.plane);
  std::printf("smoothed luv max error %.3g\n", err);
  EXPECT_LE(err, 2e-7f);
}

TEST_F(ChannelsGoldenSmall, RawMagnitude) {
  const std::vector<float> g = golden("gradMag_unnorm.bin");
  const float err = max_error(g, kH, kW, 1, stages_.mag.data(), kW, stages_.plane);
  std::printf("raw magnitude max error %.3g\n", err);
  // Same inputs to the bit up to 6e-8 (smoothing), same approximations: relative 1e-5.
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const float ref = test::matlab_at(g, kH, kW, y, x, 0);
      ASSERT_NEAR(stages_.mag[y * kW + x], ref, 1e-5f * ref + 1e-9f) << y << "," << x;
    }
}

TEST_F(ChannelsGoldenSmall, Orientation) {
  const std::vector<float> g = golden("gradOri.bin");
  int off_by_table_step = 0;
  float worst = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const float ref = test::matlab_at(g, kH, kW, y, x, 0);
      float d = std::fabs(stages_.ori[y * kW + x] - ref);
      d = std::min(d, 3.14159265f - d);  // 0 and pi are the same orientation
      worst = std::max(worst, d);
      if (d > 1e-6f) ++off_by_table_step;
    }
  std::printf("orientation max error %.3g rad, %d of %d pixels differ\n", worst, off_by_table_step, kH * kW);
  EXPECT_LE(worst, 0.02f);                      // one acos-table step at most
  EXPECT_LE(off_by_table_step, kH * kW / 100);  // and for hardly any pixel (measured: none)
}

TEST_F(ChannelsGoldenSmall, NormalisedMagnitude) {
  const float err = max_error(golden("gradMag_norm.bin"), kH, kW, 1, stages_.norm.data(), kW, stages_.plane);
  std::printf("normalised magnitude max error %.3g\n", err);
  EXPECT_LE(err, 5e-4f);
}

TEST_F(ChannelsGoldenSmall, Histograms) {
  const float err = max_error(golden("gradHist.bin"), kCellsH, kCellsW, 6, stages_.hist.data(), kCellsW,
                              kCellsH * kCellsW);
  std::printf("histogram max error %.3g\n", err);
  EXPECT_LE(err, 1e-4f);
}

TEST_F(ChannelsGoldenSmall, FinalChannelsThroughChannelComputer) {
  ChannelPlanes out;
  ASSERT_NO_FATAL_FAILURE(compute_final_channels(Arithmetic::kReference, &out));
  ASSERT_EQ(out.width, kCellsW);
  ASSERT_EQ(out.height, kCellsH);
  ASSERT_EQ(out.channels, 10);
  const std::vector<float> all = golden("chns_all_concat.bin");
  const float err_colour = max_error(golden("chns_color.bin"), kCellsH, kCellsW, 3, out.plane(0), out.row_stride,
                                     out.channel_stride);
  const float err_mag = max_error(golden("chns_gradMag.bin"), kCellsH, kCellsW, 1, out.plane(3), out.row_stride,
                                  out.channel_stride);
  const float err_all = max_error(all, kCellsH, kCellsW, 10, out.data, out.row_stride, out.channel_stride);
  std::printf("final channels max error: colour %.3g, magnitude %.3g, all %.3g\n", err_colour, err_mag, err_all);
  EXPECT_LE(err_colour, 2e-7f);
  EXPECT_LE(err_mag, 1e-4f);
  EXPECT_LE(err_all, 1e-4f);
}

// Runs a test body with one ISA forced (every ISA this binary and CPU have; others skip).
class ChannelsGolden640x480 : public test::ForcedIsaTest {};

// Final channels of test640x480 in `arithmetic`, as 10 row-major 120 x 160 planes.
std::vector<float> final_640x480(Arithmetic arithmetic) {
  test::RgbImage img;
  EXPECT_TRUE(test::read_ppm(test::data_path("golden/test640x480.ppm"), &img));
  ChannelConfig cfg;
  cfg.arithmetic = arithmetic;
  test::InArena<ChannelComputer> chn;
  EXPECT_EQ(chn.init(cfg, img.width, img.height), Status::kOk);
  ChannelPlanes out;
  EXPECT_EQ(chn.compute(img.view(), &out), Status::kOk);
  EXPECT_EQ(out.width, 160);
  EXPECT_EQ(out.height, 120);
  std::vector<float> v;
  for (int k = 0; k < out.channels; ++k)
    for (int y = 0; y < out.height; ++y)
      for (int x = 0; x < out.width; ++x) v.push_back(out.at(k, y, x));
  return v;
}

// Largest |ours - golden| of final_640x480's planes [k0, k1), printed per channel.
float max_error_640x480(const std::vector<float>& ours, int k0 = 0, int k1 = 10) {
  const std::vector<float> g = test::read_floats(test::data_path("golden/chns_640x480_all_float32_120x160x10.bin"));
  EXPECT_EQ(g.size(), 120u * 160u * 10u);
  if (g.size() != ours.size()) return INFINITY;
  float worst = 0;
  double sum_err = 0;
  for (int k = k0; k < k1; ++k) {
    float worst_k = 0;
    for (int y = 0; y < 120; ++y)
      for (int x = 0; x < 160; ++x) {
        const float d = std::fabs(ours[(k * 120 + y) * 160 + x] - test::matlab_at(g, 120, 160, y, x, k));
        worst_k = std::max(worst_k, d);
        sum_err += d;
      }
    std::printf("channel %d max error %.3g\n", k, worst_k);
    worst = std::max(worst, worst_k);
  }
  std::printf("640x480 channels %d-%d: max error %.3g, mean %.3g\n", k0, k1 - 1, worst,
              sum_err / (120.0 * 160 * (k1 - k0)));
  return worst;
}

TEST_P(ChannelsGolden640x480, FinalChannelsWithin1e3) {
  const float worst = max_error_640x480(final_640x480(Arithmetic::kReference));
  EXPECT_LE(worst, 1e-3f);  // the requirement
  EXPECT_LE(worst, 2e-4f);  // measured 7.9e-5: regression guard
}

// The portable arithmetic: the same bits on every ISA; colour within the requirement (see the
// top for why the other channels are not).
TEST_P(ChannelsGolden640x480, PortableFinalChannelsEqualToScalar) {
  const std::vector<float> ours = final_640x480(Arithmetic::kPortable);
  EXPECT_LE(max_error_640x480(ours, 0, 3), 1e-3f);  // the requirement (measured 2.3e-4)
  EXPECT_LE(max_error_640x480(ours, 3, 4), 0.02f);  // measured 0.012: regression guard
  EXPECT_LE(max_error_640x480(ours, 4, 10), 0.1f);  // measured 0.067: regression guard
  ASSERT_TRUE(force_isa(Isa::Scalar));
  const std::vector<float> scalar = final_640x480(Arithmetic::kPortable);
  ASSERT_EQ(ours.size(), scalar.size());
  EXPECT_EQ(std::memcmp(ours.data(), scalar.data(), ours.size() * sizeof(float)), 0) << isa_name(GetParam());
}

TEST_F(ChannelsGoldenSmall, PortableFinalChannelsThroughChannelComputer) {
  ChannelPlanes out;
  ASSERT_NO_FATAL_FAILURE(compute_final_channels(Arithmetic::kPortable, &out));
  const float err_colour = max_error(golden("chns_color.bin"), kCellsH, kCellsW, 3, out.plane(0), out.row_stride,
                                     out.channel_stride);
  const float err_all = max_error(golden("chns_all_concat.bin"), kCellsH, kCellsW, 10, out.data, out.row_stride,
                                  out.channel_stride);
  std::printf("portable final channels max error: colour %.3g, all %.3g\n", err_colour, err_all);
  EXPECT_LE(err_colour, 1e-3f);  // the requirement
  EXPECT_LE(err_all, 0.03f);     // measured 0.0155: regression guard (see the top)
}

INSTANTIATE_TEST_SUITE_P(EveryIsa, ChannelsGolden640x480, ::testing::ValuesIn(kAllIsas), test::isa_test_name);

}  // namespace
}  // namespace ubd

namespace ubd {
namespace {

// Channels of test640x480 for a configuration, copied out as row-major planes.
std::vector<float> frame_channels(const ChannelConfig& cfg, const test::RgbImage& img, ChannelPlanes* shape) {
  test::InArena<ChannelComputer> chn;
  EXPECT_EQ(chn.init(cfg, img.width, img.height), Status::kOk);
  ChannelPlanes out;
  EXPECT_EQ(chn.compute(img.view(), &out), Status::kOk);
  std::vector<float> values;
  for (int k = 0; k < out.channels; ++k)
    for (int y = 0; y < out.height; ++y)
      for (int x = 0; x < out.width; ++x) values.push_back(out.at(k, y, x));
  *shape = out;
  shape->data = nullptr;
  return values;
}

// The grey plane of the frame through the scalar kernel, and its smoothed version.
std::vector<float> frame_gray(const test::RgbImage& img) {
  std::vector<float> g(static_cast<std::size_t>(img.width) * img.height);
  scalar::gray(img.pixels.data(), img.width * 3, PixelLayout{3, 0, 1, 2}, img.width, img.height, g.data(), img.width);
  return g;
}

class ChannelSets : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(test::read_ppm(test::data_path("golden/test640x480.ppm"), &img_)); }
  test::RgbImage img_;
};

TEST_F(ChannelSets, LbpIsAppendedAndLeavesTheOtherChannelsUnchanged) {
  ChannelPlanes base_shape, lbp_shape;
  const std::vector<float> base = frame_channels(ChannelConfig{}, img_, &base_shape);
  ChannelConfig cfg;
  cfg.lbp = true;
  const std::vector<float> with_lbp = frame_channels(cfg, img_, &lbp_shape);
  ASSERT_EQ(lbp_shape.channels, 11);
  ASSERT_EQ(with_lbp.size(), base.size() / 10 * 11);
  EXPECT_TRUE(std::equal(base.begin(), base.end(), with_lbp.begin()));
  // The LBP channel is the block mean of the per-pixel codes of the (unsmoothed) grey plane.
  const std::vector<float> gray = frame_gray(img_);
  std::vector<float> codes(gray.size());
  scalar::lbp(gray.data(), img_.width, img_.width, img_.height, codes.data(), img_.width);
  const std::size_t cells = static_cast<std::size_t>(lbp_shape.width) * lbp_shape.height;
  for (int cy = 0; cy < lbp_shape.height; ++cy)
    for (int cx = 0; cx < lbp_shape.width; ++cx) {
      double sum = 0;
      for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) sum += codes[(cy * 4 + y) * img_.width + cx * 4 + x];
      const float v = with_lbp[10 * cells + cy * lbp_shape.width + cx];
      ASSERT_NEAR(v, sum / 16, 1e-5) << cy << "," << cx;
      ASSERT_GE(v, 0.0f);
      ASSERT_LE(v, 1.0f);
    }
}

TEST_F(ChannelSets, GreyAndColourlessSetsTakeGradientsOnTheSmoothedGreyPlane) {
  ChannelConfig grey_cfg;
  grey_cfg.color = ColorMode::kGray;
  ChannelPlanes grey_shape, none_shape;
  const std::vector<float> grey = frame_channels(grey_cfg, img_, &grey_shape);
  ASSERT_EQ(grey_shape.channels, 8);  // grey, M, H0..H5
  ChannelConfig none_cfg;
  none_cfg.color = ColorMode::kNone;
  none_cfg.lbp = true;
  const std::vector<float> none = frame_channels(none_cfg, img_, &none_shape);
  ASSERT_EQ(none_shape.channels, 8);  // M, H0..H5, LBP
  const std::size_t cells = static_cast<std::size_t>(grey_shape.width) * grey_shape.height;
  // Same gradient input (smoothed grey) -> the same M and H channels, bit for bit.
  EXPECT_TRUE(std::equal(grey.begin() + cells, grey.end(), none.begin()));
  // The grey channel is the block mean of the smoothed grey plane.
  const std::vector<float> gray = frame_gray(img_);
  std::vector<float> smooth(gray.size()), scratch(gray.size());
  scalar::conv_tri(gray.data(), img_.width, smooth.data(), img_.width, img_.width, img_.height, 1, scratch.data());
  for (int cy = 0; cy < grey_shape.height; cy += 7)
    for (int cx = 0; cx < grey_shape.width; cx += 5) {
      double sum = 0;
      for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) sum += smooth[(cy * 4 + y) * img_.width + cx * 4 + x];
      ASSERT_NEAR(grey[cy * grey_shape.width + cx], sum / 16, 1e-5) << cy << "," << cx;
    }
}

// The reference converts to LUV with its approximate reciprocal only when the pixel count is
// a multiple of 4; other images get exact division (this matters: without it 19 of the 83
// Penn-Fudan dev images gave different detections). chnsPyramid converts the whole frame
// (ChannelComputer::convert applies the rule), chnsCompute crops to multiples of shrink first
// (so compute() always takes the approximate path).
TEST_F(ChannelSets, LuvFollowsTheReferencesPixelCountRule) {
  const auto crop = [&](int w, int h) {
    std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * h * 3);
    for (int y = 0; y < h; ++y)
      std::copy_n(&img_.pixels[(static_cast<std::size_t>(y + 200) * img_.width + 300) * 3], w * 3, &px[y * w * 3]);
    return px;
  };
  ChannelConfig cfg;
  cfg.arithmetic = Arithmetic::kReference;  // the rule is the reference arithmetic's
  for (const int h : {48, 47}) {            // 61 x 48: a multiple of 4 pixels; 61 x 47: not
    const int w = 61;
    const std::vector<std::uint8_t> px = crop(w, h);
    const std::size_t plane = static_cast<std::size_t>(w) * h;
    std::vector<float> got(3 * plane), want(3 * plane);
    float* planes[3] = {&got[0], &got[plane], &got[2 * plane]};
    ChannelComputer::convert(ImageView{px.data(), w, h, w * 3, PixelFormat::kRgb8}, cfg, planes, nullptr, w);
    if ((w * h) % 4 == 0)
      scalar::luv(px.data(), w * 3, PixelLayout{}, w, h, &want[0], &want[plane], &want[2 * plane], w);
    else scalar::luv_exact_division(px.data(), w * 3, PixelLayout{}, w, h, &want[0], &want[plane], &want[2 * plane], w);
    EXPECT_EQ(got, want) << h;
  }
  // compute() on 61 x 47: the colour channels of the 60 x 44 crop converted the approximate way.
  const int w = 61, h = 47, cw = 60, ch = 44;
  const std::vector<std::uint8_t> px = crop(w, h);
  std::vector<std::uint8_t> buf(ChannelComputer::arena_bytes(cfg, w, h));
  Arena arena(buf.data(), buf.size());
  ChannelComputer chn;
  ASSERT_EQ(chn.init(cfg, w, h, arena), Status::kOk);
  ChannelPlanes out;
  ASSERT_EQ(chn.compute(ImageView{px.data(), w, h, w * 3, PixelFormat::kRgb8}, &out), Status::kOk);
  const std::size_t plane = static_cast<std::size_t>(cw) * ch;
  std::vector<float> luv(3 * plane), smooth(plane), scratch(plane);
  scalar::luv(px.data(), w * 3, PixelLayout{}, cw, ch, &luv[0], &luv[plane], &luv[2 * plane], cw);
  for (int c = 0; c < 3; ++c) {
    scalar::conv_tri(&luv[c * plane], cw, smooth.data(), cw, cw, ch, 1, scratch.data());
    for (int cy = 0; cy < out.height; ++cy)
      for (int cx = 0; cx < out.width; ++cx) {
        double sum = 0;
        for (int y = 0; y < 4; ++y)
          for (int x = 0; x < 4; ++x) sum += smooth[(cy * 4 + y) * cw + cx * 4 + x];
        ASSERT_NEAR(out.at(c, cy, cx), sum / 16, 1e-6) << c << " " << cy << "," << cx;
      }
  }
  // The two conversions really differ (so the checks above can tell them apart).
  const std::uint8_t one[3] = {200, 30, 90};
  float l1, u1, v1, l2, u2, v2;
  scalar::luv(one, 3, PixelLayout{}, 1, 1, &l1, &u1, &v1, 1);
  scalar::luv_exact_division(one, 3, PixelLayout{}, 1, 1, &l2, &u2, &v2, 1);
  EXPECT_EQ(l1, l2);
  EXPECT_NE(u1, u2);
}

// Portable arithmetic has one conversion (exact division, in the reference's SSE operation
// order) for every frame, whatever its pixel count.
TEST_F(ChannelSets, PortableLuvIsOneConversionForEveryFrame) {
  ChannelConfig cfg;
  cfg.arithmetic = Arithmetic::kPortable;
  for (const int h : {48, 47}) {
    const int w = 61;
    std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * h * 3);
    for (int y = 0; y < h; ++y)
      std::copy_n(&img_.pixels[(static_cast<std::size_t>(y + 200) * img_.width + 300) * 3], w * 3, &px[y * w * 3]);
    const std::size_t plane = static_cast<std::size_t>(w) * h;
    std::vector<float> got(3 * plane), want(3 * plane);
    float* planes[3] = {&got[0], &got[plane], &got[2 * plane]};
    ChannelComputer::convert(ImageView{px.data(), w, h, w * 3, PixelFormat::kRgb8}, cfg, planes, nullptr, w);
    scalar::portable::luv(px.data(), w * 3, PixelLayout{}, w, h, &want[0], &want[plane], &want[2 * plane], w);
    EXPECT_EQ(got, want) << h;
  }
}

}  // namespace
}  // namespace ubd
