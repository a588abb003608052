// The scalar channel kernels on small inputs whose results can be worked out by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "simd/channel_kernels.h"
#include "simd/channels/table/channel_scalar.h"
#include "tests/support/resample_axis.h"

namespace ubd {
namespace {

constexpr float kPi = 3.14159265f;
constexpr float kApproxRel = 1.5f / 4096;  // the reference's rcp/rsqrt relative error bound

TEST(ReferenceApprox, WithinTheDocumentedErrorAndSpecialCases) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> exponent(-60.0f, 60.0f);
  for (int i = 0; i < 200000; ++i) {
    const float x = std::exp2(exponent(rng));
    EXPECT_NEAR(reference_rcp(x) * x, 1.0f, kApproxRel) << x;
    EXPECT_NEAR(reference_rsqrt(x) * std::sqrt(x), 1.0f, kApproxRel) << x;
    EXPECT_EQ(reference_rcp(-x), -reference_rcp(x));
  }
  EXPECT_EQ(reference_rcp(0.0f), std::numeric_limits<float>::infinity());
  EXPECT_EQ(reference_rcp(-0.0f), -std::numeric_limits<float>::infinity());
  EXPECT_EQ(reference_rsqrt(0.0f), std::numeric_limits<float>::infinity());
  EXPECT_EQ(reference_rcp(std::numeric_limits<float>::infinity()), 0.0f);
  EXPECT_TRUE(std::isnan(reference_rsqrt(-1.0f)));
  // Exponent scaling is exact: only the mantissa goes through the table.
  EXPECT_EQ(reference_rcp(3.0f) * 0.25f, reference_rcp(12.0f));
  EXPECT_EQ(reference_rsqrt(3.0f) * 0.5f, reference_rsqrt(12.0f));
}

TEST(LuvKernel, BlackWhiteAndGreyAxis) {
  const std::uint8_t px[9] = {0, 0, 0, 255, 255, 255, 128, 128, 128};
  float l[3], u[3], v[3];
  scalar::luv(px, 9, PixelLayout{3, 0, 1, 2}, 3, 1, l, u, v, 3);
  EXPECT_EQ(l[0], 0.0f);
  EXPECT_FLOAT_EQ(u[0], 88.0f / 270);
  EXPECT_FLOAT_EQ(v[0], 134.0f / 270);
  EXPECT_NEAR(l[1], 100.0f / 270, 1e-6f);  // Y = 1 -> L = 116 - 16
  // Grey pixels have the white point's chromaticity: U, V at their offsets (rcp error aside).
  EXPECT_NEAR(u[1], 88.0f / 270, 1e-3f);
  EXPECT_NEAR(v[1], 134.0f / 270, 1e-3f);
  EXPECT_NEAR(u[2], 88.0f / 270, 1e-3f);
  // Y = 128/255: L = 116 * Y^(1/3) - 16 through the 1024-step table.
  const float y = static_cast<float>(static_cast<int>(128.0f / 255 * 1024)) / 1024;
  EXPECT_NEAR(l[2], (116 * std::cbrt(y) - 16) / 270, 1e-5f);
  // Byte order and grey layouts are only different reads of the same colour.
  const std::uint8_t bgr[3] = {30, 20, 10}, rgb[3] = {10, 20, 30};
  float l1, u1, v1, l2, u2, v2;
  scalar::luv(bgr, 3, PixelLayout{3, 2, 1, 0}, 1, 1, &l1, &u1, &v1, 1);
  scalar::luv(rgb, 3, PixelLayout{3, 0, 1, 2}, 1, 1, &l2, &u2, &v2, 1);
  EXPECT_EQ(l1, l2);
  EXPECT_EQ(u1, u2);
  EXPECT_EQ(v1, v2);
}

TEST(GrayKernel, Weights) {
  const std::uint8_t px[6] = {255, 0, 0, 255, 255, 255};
  float g[2];
  scalar::gray(px, 6, PixelLayout{3, 0, 1, 2}, 2, 1, g, 2);
  EXPECT_NEAR(g[0], 0.2989360213f, 1e-6f);
  EXPECT_NEAR(g[1], 1.0f, 1e-6f);
  const std::uint8_t grey[2] = {0, 51};
  scalar::gray(grey, 2, PixelLayout{1, 0, 0, 0}, 2, 1, g, 2);
  EXPECT_EQ(g[0], 0.0f);
  EXPECT_FLOAT_EQ(g[1], 0.2f);
}

std::vector<float> conv(const std::vector<float>& in, int w, int h, int r) {
  std::vector<float> out(in.size()), scratch(conv_tri_scratch_floats(w, h));
  scalar::conv_tri(in.data(), w, out.data(), w, w, h, r, scratch.data());
  return out;
}

TEST(ConvTriKernel, Radius1DeltaIsTheOuterProductOf121) {
  std::vector<float> img(25, 0.0f);
  img[2 * 5 + 2] = 1;
  const std::vector<float> out = conv(img, 5, 5, 1);
  EXPECT_FLOAT_EQ(out[2 * 5 + 2], 4.0f / 16);
  EXPECT_FLOAT_EQ(out[2 * 5 + 1], 2.0f / 16);
  EXPECT_FLOAT_EQ(out[1 * 5 + 2], 2.0f / 16);
  EXPECT_FLOAT_EQ(out[1 * 5 + 1], 1.0f / 16);
  EXPECT_EQ(out[0], 0.0f);
}

TEST(ConvTriKernel, Radius5DeltaAndSymmetricBorders) {
  const int n = 21;
  std::vector<float> img(n * n, 0.0f);
  img[10 * n + 10] = 1;
  const std::vector<float> out = conv(img, n, n, 5);
  EXPECT_NEAR(out[10 * n + 10], (6.0f / 36) * (6.0f / 36), 1e-7f);
  EXPECT_NEAR(out[10 * n + 13], (6.0f / 36) * (3.0f / 36), 1e-7f);
  EXPECT_NEAR(out[7 * n + 13], (3.0f / 36) * (3.0f / 36), 1e-7f);
  EXPECT_EQ(out[10 * n + 16], 0.0f);
  // One row: x[-1] = x[0] at the border, so [0 0 0 0 1] -> last = (0 + 2 + 1) / 4.
  const std::vector<float> row = conv({0, 0, 0, 0, 1}, 5, 1, 1);
  EXPECT_FLOAT_EQ(row[4], 3.0f / 4);
  EXPECT_FLOAT_EQ(row[3], 1.0f / 4);
  EXPECT_EQ(row[2], 0.0f);
  // Symmetric borders keep a constant plane constant, for any radius and tiny planes.
  for (int r : {1, 2, 5}) {
    for (int size : {1, 2, 3, 7}) {
      const std::vector<float> flat = conv(std::vector<float>(size * (size + 1), 0.5f), size, size + 1, r);
      for (float v : flat) EXPECT_NEAR(v, 0.5f, 1e-6f) << r << " " << size;
    }
  }
}

TEST(ConvTriKernel, InPlaceEqualsOutOfPlace) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> d(0, 1);
  const int w = 13, h = 9;
  std::vector<float> img(w * h);
  for (float& v : img) v = d(rng);
  for (int r : {1, 5}) {
    const std::vector<float> ref = conv(img, w, h, r);
    std::vector<float> inplace = img, scratch(conv_tri_scratch_floats(w, h));
    scalar::conv_tri(inplace.data(), w, inplace.data(), w, w, h, r, scratch.data());
    EXPECT_EQ(inplace, ref);
  }
}

// The triangle filter in double precision, straight from its definition: weights
// (r + 1 - |d|) / (r + 1)^2 per axis, symmetric borders.
std::vector<double> conv_exact(const std::vector<float>& in, int w, int h, int r) {
  auto reflect = [](int i, int n) {
    while (i < 0 || i >= n) i = i < 0 ? -1 - i : 2 * n - 1 - i;
    return i;
  };
  const double norm = 1.0 / ((r + 1.0) * (r + 1.0));
  std::vector<double> rows(in.size()), out(in.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double acc = 0;
      for (int d = -r; d <= r; ++d) acc += (r + 1 - std::abs(d)) * static_cast<double>(in[y * w + reflect(x + d, w)]);
      rows[y * w + x] = acc * norm;
    }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double acc = 0;
      for (int d = -r; d <= r; ++d) acc += (r + 1 - std::abs(d)) * rows[reflect(y + d, h) * w + x];
      out[y * w + x] = acc * norm;
    }
  return out;
}

TEST(ConvTriKernel, PairSumsStayWithinAFewUlpsOfTheExactFilter) {
  // A camera-sized plane of magnitudes with a wide dynamic range (bright edges next to
  // flat areas, where a running sum would carry the rounding of the edges into the
  // flat part): every output of radius r within 4 float roundings of its size, relative
  // to the largest input in its window, and no drift along the 640-sample rows.
  const int w = 640, h = 48;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> d(0, 1);
  std::vector<float> img(w * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img[y * w + x] = (x / 37 + y / 11) % 3 == 0 ? 50.0f * d(rng) : 1e-4f * d(rng);
  for (int r : {1, 2, 3, 4, 5, 6, 8}) {
    const std::vector<float> got = conv(img, w, h, r);
    const std::vector<double> want = conv_exact(img, w, h, r);
    double worst = 0;  // in units of eps * (largest input in the window)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        float peak = 0;
        for (int yy = std::max(0, y - r); yy <= std::min(h - 1, y + r); ++yy)
          for (int xx = std::max(0, x - r); xx <= std::min(w - 1, x + r); ++xx) peak = std::max(peak, img[yy * w + xx]);
        const double err = std::fabs(got[y * w + x] - want[y * w + x]) /
                           (peak * static_cast<double>(std::numeric_limits<float>::epsilon()));
        worst = std::max(worst, err);
      }
    std::printf("radius %d: max error %.2f eps x window peak\n", r, worst);
    EXPECT_LE(worst, 4.0) << r;
  }
}

TEST(GradMagKernel, RampsFlatAndMaxOverChannels) {
  const int w = 5, h = 4;
  std::vector<float> ramp_x(w * h), ramp_y(w * h), flat(w * h, 0.3f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      ramp_x[y * w + x] = 0.1f * x;
      ramp_y[y * w + x] = 0.2f * y;
    }
  std::vector<float> mag(w * h), ori(w * h);
  const float* px[1] = {ramp_x.data()};
  scalar::grad_mag(px, 1, w, w, h, mag.data(), ori.data(), w);
  for (int i = 0; i < w * h; ++i) {
    EXPECT_NEAR(mag[i], 0.1f, 0.1f * 2 * kApproxRel) << i;     // one-sided at borders: same slope
    EXPECT_TRUE(ori[i] < 0.03f || ori[i] > kPi - 0.03f) << i;  // horizontal gradient: angle ~0
  }
  const float* py[1] = {ramp_y.data()};
  scalar::grad_mag(py, 1, w, w, h, mag.data(), ori.data(), w);
  for (int i = 0; i < w * h; ++i) {
    EXPECT_NEAR(mag[i], 0.2f, 0.2f * 2 * kApproxRel) << i;
    EXPECT_NEAR(ori[i], kPi / 2, 1e-6f) << i;
  }
  const float* pf[1] = {flat.data()};
  scalar::grad_mag(pf, 1, w, w, h, mag.data(), ori.data(), w);
  for (int i = 0; i < w * h; ++i) {
    EXPECT_NEAR(mag[i], 1e-10f, 1e-13f);
    EXPECT_NEAR(ori[i], kPi / 2, 1e-6f);
  }
  // The stronger plane wins, wherever it is in the stack.
  std::vector<float> mag2(w * h), ori2(w * h);
  const float* stack[3] = {flat.data(), ramp_y.data(), ramp_x.data()};
  scalar::grad_mag(stack, 3, w, w, h, mag2.data(), ori2.data(), w);
  scalar::grad_mag(py, 1, w, w, h, mag.data(), ori.data(), w);
  EXPECT_EQ(mag2, mag);
  EXPECT_EQ(ori2, ori);
  // A diagonal gradient (gx = gy > 0) points at 45 degrees; gx = -gy at 135 degrees.
  std::vector<float> diag(w * h), anti(w * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      diag[y * w + x] = 0.1f * (x + y);
      anti[y * w + x] = 0.1f * (y - x);
    }
  const float* pd[1] = {diag.data()};
  scalar::grad_mag(pd, 1, w, w, h, mag.data(), ori.data(), w);
  EXPECT_NEAR(ori[1 * w + 2], kPi / 4, 2e-3f);
  EXPECT_NEAR(mag[1 * w + 2], 0.1f * std::sqrt(2.0f), 1e-3f);
  const float* pa[1] = {anti.data()};
  scalar::grad_mag(pa, 1, w, w, h, mag.data(), ori.data(), w);
  EXPECT_NEAR(ori[1 * w + 2], 3 * kPi / 4, 2e-3f);
  // Orientation is optional.
  scalar::grad_mag(px, 1, w, w, h, mag.data(), nullptr, w);
  EXPECT_NEAR(mag[0], 0.1f, 1e-3f);
}

// A band told which of its neighbour rows exist is the same rows of the whole-plane
// kernel bit for bit (what lets a strip skip halo rows); without neighbours it is the
// whole-plane kernel of just those rows (one-sided differences at its own ends).
TEST(GradMagKernel, BandEqualsTheSameRowsOfTheWholePlane) {
  const int w = 7, h = 6;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> value(0.0f, 1.0f);
  std::vector<float> a(w * h), b(w * h);
  for (float& v : a) v = value(rng);
  for (float& v : b) v = value(rng);
  const float* whole[2] = {a.data(), b.data()};
  std::vector<float> mag(w * h), ori(w * h);
  scalar::grad_mag(whole, 2, w, w, h, mag.data(), ori.data(), w);
  auto same_bits = [](const float* x, const float* y, int n) { return std::memcmp(x, y, n * sizeof(float)) == 0; };
  for (int first = 0; first < h; ++first)
    for (int end = first + 1; end <= h; ++end) {
      const int rows = end - first;
      const float* band[2] = {a.data() + first * w, b.data() + first * w};
      std::vector<float> bm(w * rows), bo(w * rows);
      scalar::grad_mag_band(band, 2, w, w, rows, first > 0, end < h, bm.data(), bo.data(), w);
      EXPECT_TRUE(same_bits(bm.data(), mag.data() + first * w, w * rows)) << "rows " << first << ".." << end;
      EXPECT_TRUE(same_bits(bo.data(), ori.data() + first * w, w * rows)) << "rows " << first << ".." << end;
      // No neighbour rows: the band is a plane of its own.
      std::vector<float> own_m(w * rows), own_o(w * rows);
      scalar::grad_mag(band, 2, w, w, rows, own_m.data(), own_o.data(), w);
      scalar::grad_mag_band(band, 2, w, w, rows, false, false, bm.data(), bo.data(), w);
      EXPECT_TRUE(same_bits(bm.data(), own_m.data(), w * rows)) << "rows " << first << ".." << end;
      EXPECT_TRUE(same_bits(bo.data(), own_o.data(), w * rows)) << "rows " << first << ".." << end;
    }
  // A one-row band with only the row above: Gy = I[y] - I[y-1] (one-sided, scale 1).
  const float col[3] = {0.0f, 0.5f, 0.75f};  // a 1-pixel-wide plane: Gx = 0
  const float* mid[1] = {col + 1};
  float m = 0, o = 0;
  scalar::grad_mag_band(mid, 1, 1, 1, 1, true, false, &m, &o, 1);
  EXPECT_NEAR(m, 0.5f, 0.5f * 2 * kApproxRel);
  EXPECT_NEAR(o, kPi / 2, 1e-6f);
}

// The acos-index forms: grad_mag_band_acos_index leaves the index whose table entry is the
// angle grad_mag_band gives (same magnitudes), and grad_hist_acos_index of those indices is
// grad_hist of the angles.
TEST(GradMagKernel, AcosIndexFormsEqualTheAngleForms) {
  const int w = 9, h = 8;
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> value(0.0f, 1.0f);
  std::vector<float> a(w * (h + 1));  // the band's h rows and the row below it
  for (float& v : a) v = value(rng);
  const float* planes[1] = {a.data()};
  std::vector<float> mag(w * h), ori(w * h), mag2(w * h);
  std::vector<std::int32_t> index(w * h);
  scalar::grad_mag_band(planes, 1, w, w, h, false, true, mag.data(), ori.data(), w);
  scalar::grad_mag_band_acos_index(planes, 1, w, w, h, false, true, mag2.data(), index.data(), w);
  EXPECT_EQ(std::memcmp(mag.data(), mag2.data(), mag.size() * sizeof(float)), 0);
  for (int i = 0; i < w * h; ++i) EXPECT_EQ(grad_acos_table()[index[i]], ori[i]) << i;
  std::vector<float> from_angles(2 * 6 * 2, -1.0f), from_index(2 * 6 * 2, -2.0f);
  scalar::grad_hist(mag.data(), ori.data(), w, w, h, 4, 6, from_angles.data(), 2, 4);
  scalar::grad_hist_acos_index(mag.data(), index.data(), w, w, h, 4, 6, from_index.data(), 2, 4);
  EXPECT_EQ(std::memcmp(from_angles.data(), from_index.data(), from_index.size() * sizeof(float)), 0);
}

TEST(GradMagNormKernel, DividesBySmoothedPlusConstant) {
  std::vector<float> m = {1.0f, 2.0f, 0.5f}, s = {0.995f, 0.0f, 0.245f};
  scalar::grad_mag_norm(m.data(), s.data(), 3, 3, 1, 0.005f);
  EXPECT_NEAR(m[0], 1.0f, kApproxRel);
  EXPECT_NEAR(m[1], 400.0f, 400.0f * kApproxRel);
  EXPECT_NEAR(m[2], 2.0f, 2.0f * kApproxRel);
}

TEST(GradHistKernel, LinearOrientationSplitAndWrap) {
  const int bin = 2, bins = 6, w = 4, h = 2;  // two cells side by side
  std::vector<float> mag(w * h, 1.0f), ori(w * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < 2; ++x) ori[y * w + x] = kPi / 12;     // halfway between bins 0 and 1
    for (int x = 2; x < 4; ++x) ori[y * w + x] = kPi - 1e-6f;  // just below pi: wraps to bin 0
  }
  std::vector<float> hist(bins * 2, -1.0f);  // the kernel overwrites
  scalar::grad_hist(mag.data(), ori.data(), w, w, h, bin, bins, hist.data(), 2, 2);
  EXPECT_NEAR(hist[0 * 2 + 0], 0.5f, 1e-5f);  // 4 pixels * 1/4 each, half to bin 0
  EXPECT_NEAR(hist[1 * 2 + 0], 0.5f, 1e-5f);
  for (int k = 2; k < bins; ++k) EXPECT_EQ(hist[k * 2 + 0], 0.0f);
  EXPECT_NEAR(hist[0 * 2 + 1], 1.0f, 1e-5f);  // bin 5 -> bin 0 interpolation
  EXPECT_NEAR(hist[5 * 2 + 1], 0.0f, 1e-5f);
  // Total mass is the mean magnitude per cell.
  float total = 0;
  for (float v : hist) total += v;
  EXPECT_NEAR(total, 2.0f, 1e-5f);
  // Pixels beyond the last whole cell are ignored.
  std::vector<float> hist3(bins, 0.0f);
  scalar::grad_hist(mag.data(), ori.data(), w, 3, 2, bin, bins, hist3.data(), 1, 1);
  EXPECT_NEAR(hist3[0] + hist3[1], 1.0f, 1e-5f);
}

TEST(LbpKernel, HandComputedCodes) {
  // Flat: every neighbour >= centre -> 8 ones, uniform, code 8.
  std::vector<float> flat(9, 0.4f), out(9);
  scalar::lbp(flat.data(), 3, 3, 3, out.data(), 3);
  for (float v : out) EXPECT_FLOAT_EQ(v, 8.0f / 9);
  // Bright centre: no neighbour >= centre -> code 0.
  std::vector<float> spot(9, 0.0f);
  spot[4] = 1;
  scalar::lbp(spot.data(), 3, 3, 3, out.data(), 3);
  EXPECT_EQ(out[4], 0.0f);
  // Vertical step (columns >= 3 bright): on the bright side of the edge E, NE, N, S, SE are
  // >= centre and W, NW, SW are not: one run of 5 ones -> uniform, code 5.
  std::vector<float> step(25, 0.0f), out5(25);
  for (int y = 0; y < 5; ++y)
    for (int x = 3; x < 5; ++x) step[y * 5 + x] = 1;
  scalar::lbp(step.data(), 5, 5, 5, out5.data(), 5);
  EXPECT_FLOAT_EQ(out5[2 * 5 + 3], 5.0f / 9);
  EXPECT_FLOAT_EQ(out5[2 * 5 + 2], 8.0f / 9);  // dark side: equal or brighter everywhere
  // Checkerboard: neighbours alternate -> 8 transitions, non-uniform, code 9.
  std::vector<float> checker(9);
  for (int i = 0; i < 9; ++i) checker[i] = static_cast<float>((i / 3 + i % 3) % 2 == 0);
  scalar::lbp(checker.data(), 3, 3, 3, out.data(), 3);
  EXPECT_FLOAT_EQ(out[4], 1.0f);
}

TEST(AggregateKernel, BlockMeans) {
  std::vector<float> img(8 * 4);
  for (int i = 0; i < 32; ++i) img[i] = static_cast<float>(i % 8 < 4 ? i : 100);
  float out[2];
  scalar::aggregate(img.data(), 8, 2, 1, 4, 1.0f / 16, out, 2);
  // Left block: rows 0..3, columns 0..3 of value i = 8y + x.
  float sum = 0;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) sum += static_cast<float>(8 * y + x);
  EXPECT_FLOAT_EQ(out[0], sum / 16);
  EXPECT_FLOAT_EQ(out[1], 100.0f);
}

using test::Axis;

TEST(ResampleKernel, AxisCoefficients) {
  const Axis half(4, 2);  // area average: two taps of 1/2
  EXPECT_EQ(half.begin, (std::vector<int>{0, 2, 4}));
  EXPECT_EQ(std::vector<int>(half.index.begin(), half.index.begin() + 4), (std::vector<int>{0, 1, 2, 3}));
  for (int t = 0; t < 4; ++t) EXPECT_FLOAT_EQ(half.weight[t], 0.5f);
  const Axis third(3, 2);  // output 0 covers [0, 1.5): 2/3 of sample 0, 1/3 of sample 1
  EXPECT_EQ(third.begin[1] - third.begin[0], 2);
  EXPECT_NEAR(third.weight[0], 2.0f / 3, 1e-6f);
  EXPECT_NEAR(third.weight[1], 1.0f / 3, 1e-6f);
  EXPECT_EQ(third.index[third.begin[1]], 1);
  const Axis up(2, 4);  // linear interpolation at (d + .5) / 2 - .5, clamped
  const float expect[4][2] = {{1, 0}, {0.75f, 0.25f}, {0.25f, 0.75f}, {0, 1}};
  for (int d = 0; d < 4; ++d) {
    float w0 = 0, w1 = 0;
    for (int t = up.begin[d]; t < up.begin[d + 1]; ++t) (up.index[t] == 0 ? w0 : w1) += up.weight[t];
    EXPECT_FLOAT_EQ(w0, expect[d][0]) << d;
    EXPECT_FLOAT_EQ(w1, expect[d][1]) << d;
  }
}

TEST(ResampleKernel, ConstantsScaleByRatioAndEqualSizesCopy) {
  for (int sw : {1, 3, 7, 16}) {
    for (int dw : {1, 2, 5, 16, 23}) {
      const int sh = sw + 1, dh = dw + 2;
      const Axis ax(sw, dw), ay(sh, dh);
      std::vector<float> src(sw * sh, 0.25f), dst(dw * dh), scratch(resample_scratch_floats(ax.axis, ay.axis));
      scalar::resample(src.data(), sw, dst.data(), dw, ax.axis, ay.axis, 2.0f, scratch.data());
      for (float v : dst) EXPECT_NEAR(v, 0.5f, 2e-6f) << sw << "->" << dw;
    }
  }
  std::vector<float> src = {1, 2, 3, 4, 5, 6}, dst(6), scratch(6);
  const Axis ax(3, 3), ay(2, 2);
  scalar::resample(src.data(), 3, dst.data(), 3, ax.axis, ay.axis, 1.0f, scratch.data());
  EXPECT_EQ(dst, src);
}

TEST(MultiplyKernel, ScalesRowsWithinTheirWidth) {
  std::vector<float> img = {1, 2, 9, 3, 4, 9};
  scalar::multiply(img.data(), 3, 2, 2, 0.5f);
  EXPECT_EQ(img, (std::vector<float>{0.5f, 1, 9, 1.5f, 2, 9}));
}

TEST(ChannelKernelTables, EveryTableIsComplete) {
  for (Arithmetic a : {Arithmetic::kPortable, Arithmetic::kReference})
    for (Isa isa : kAllIsas) {
      const ChannelKernels& k = channel_kernels_for(isa, a);
      EXPECT_TRUE(k.luv && k.gray && k.conv_tri && k.grad_mag && k.grad_mag_band && k.grad_mag_band_acos_index &&
                  k.grad_mag_norm && k.grad_hist && k.grad_hist_acos_index && k.lbp && k.aggregate && k.resample &&
                  k.multiply && k.resample_smooth)
          << isa_name(isa) << " " << arithmetic_name(a);
    }
  EXPECT_EQ(channel_kernels_for(Isa::Scalar).luv, &scalar::luv);
  EXPECT_EQ(channel_kernels_for(Isa::Scalar, Arithmetic::kReference).luv, &scalar::luv);
  const ChannelKernels& p = channel_kernels_for(Isa::Scalar, Arithmetic::kPortable);
  EXPECT_EQ(p.luv, &scalar::portable::luv);
  EXPECT_EQ(p.grad_mag_band_acos_index, &scalar::portable::grad_mag_band_acos_index);
  EXPECT_EQ(p.grad_mag_norm, &scalar::portable::grad_mag_norm);
  EXPECT_EQ(p.conv_tri, &scalar::conv_tri);  // the rest is shared
}

// The portable arithmetic against its definition: |G| and the normalisation are the
// correctly rounded float results, the acos index the truncated rounded quotient.
TEST(PortableArithmetic, IsCorrectlyRounded) {
  const float m2s[] = {1e-6f, 0.3f, 2.0f, 17.5f};
  for (float m2 : m2s) EXPECT_EQ(std::sqrt(m2), static_cast<float>(std::sqrt(static_cast<double>(m2))));
  std::vector<float> mag = {0.25f, 1.0f, 0.7f}, smooth = {0.1f, 0.33f, 2.0f};
  std::vector<float> want(3);
  for (int i = 0; i < 3; ++i) want[i] = static_cast<float>(double(mag[i]) / double(smooth[i] + 0.005f));
  scalar::portable::grad_mag_norm(mag.data(), smooth.data(), 3, 3, 1, 0.005f);
  EXPECT_EQ(mag, want);
  // A 3-pixel row: |G| of the middle pixel and its acos index, against the definition.
  const float row[3] = {0.1f, 0.5f, 0.9f};
  const float* planes[1] = {row};
  float m[3];
  std::int32_t index[3];
  scalar::portable::grad_mag_band_acos_index(planes, 1, 3, 3, 1, false, false, m, index, 3);
  const float gx = (0.9f - 0.1f) * 0.5f;
  EXPECT_EQ(m[1], std::sqrt(gx * gx + 0.0f));
  EXPECT_EQ(index[1], static_cast<int>(gx * 10000.0f / m[1]));
  // Flat: the reference's clamp, 1e-10, and orientation index 0 (pi/2).
  const float flat[3] = {0.5f, 0.5f, 0.5f};
  const float* flat_planes[1] = {flat};
  scalar::portable::grad_mag_band_acos_index(flat_planes, 1, 3, 3, 1, false, false, m, index, 3);
  EXPECT_EQ(m[1], 1e-10f);
  EXPECT_EQ(index[1], 0);
}

}  // namespace
}  // namespace ubd
