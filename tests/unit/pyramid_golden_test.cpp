// The fast feature pyramid of test640x480 against the toolbox's chnsPyramid with the INRIA
// detector's options (tests/golden/pyramid_640x480.txt): same scales (R/A, scale, per-axis
// scales), same padded sizes, per-level sums of all channel values within 0.5%.
//
// Measured (scalar path, x86-64): scales equal to the printed 8 decimals, sizes equal, largest
// relative sum difference 5.9e-8 (exact and approximated levels alike); asserted: 0.5% (the
// requirement) and 1e-6 (regression guard), in the reference arithmetic (simd/arithmetic.h).
// The portable arithmetic is asserted to the requirement, and to give every ISA the scalar
// pyramid bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/channels/pyramid.h"
#include "engine/channels/pyramid_scales.h"
#include "simd/isa.h"
#include "tests/support/forced_isa_test.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

struct GoldenLevel {
  bool exact = false;
  double scale = 0, scale_h = 0, scale_w = 0;
  int h = 0, w = 0, c = 0;
  double sum = 0;
};

std::vector<GoldenLevel> read_golden_levels() {
  std::vector<GoldenLevel> levels;
  std::ifstream f(test::data_path("golden/pyramid_640x480.txt"));
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    int idx = 0;
    std::string kind;
    GoldenLevel g;
    in >> idx >> kind >> g.scale >> g.scale_h >> g.scale_w >> g.h >> g.w >> g.c >> g.sum;
    if (!in) continue;
    g.exact = kind == "R";
    levels.push_back(g);
  }
  return levels;
}

double level_sum(const PyramidLevel& lvl) {
  double sum = 0;
  const ConstChannelPlanes& p = lvl.channels;
  for (int k = 0; k < p.channels; ++k)
    for (int y = 0; y < p.height; ++y)
      for (int x = 0; x < p.width; ++x) sum += p.at(k, y, x);
  return sum;
}

TEST(PyramidGolden, ScaleListMatchesToolbox) {
  const std::vector<GoldenLevel> g = read_golden_levels();
  ASSERT_EQ(g.size(), 19u);
  PyramidScale scales[PyramidConfig::kMaxLevels];
  const int n = pyramid_scales(480, 640, 4, PyramidConfig{}, scales, PyramidConfig::kMaxLevels);
  ASSERT_EQ(n, 19);
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(scales[i].exact, g[i].exact) << i;
    // The golden file prints 8 decimals.
    EXPECT_NEAR(scales[i].scale, g[i].scale, 5.1e-9) << i;
    EXPECT_NEAR(scales[i].scale_h, g[i].scale_h, 5.1e-9) << i;
    EXPECT_NEAR(scales[i].scale_w, g[i].scale_w, 5.1e-9) << i;
  }
}

// Runs a test body with one ISA forced (every ISA this binary and CPU have; others skip).
class PyramidGoldenPerIsa : public test::ForcedIsaTest {};

TEST_P(PyramidGoldenPerIsa, LevelsSizesAndSumsMatchToolbox) {
  const std::vector<GoldenLevel> g = read_golden_levels();
  ASSERT_EQ(g.size(), 19u);
  test::RgbImage img;
  ASSERT_TRUE(test::read_ppm(test::data_path("golden/test640x480.ppm"), &img));
  ChannelConfig cc;
  cc.arithmetic = Arithmetic::kReference;
  const PyramidConfig pc;
  std::vector<std::uint8_t> buf(Pyramid::arena_bytes(cc, pc, 640, 480));
  Arena arena(buf.data(), buf.size());
  Pyramid pyr;
  ASSERT_EQ(pyr.init(cc, pc, 640, 480, arena), Status::kOk);
  ASSERT_EQ(pyr.compute(img.view()), Status::kOk);
  ASSERT_EQ(pyr.level_count(), 19);
  double worst_exact = 0, worst_approx = 0;
  for (int i = 0; i < pyr.level_count(); ++i) {
    const PyramidLevel& lvl = pyr.level(i);
    EXPECT_EQ(lvl.exact, g[i].exact) << i;
    EXPECT_NEAR(lvl.scale, g[i].scale, 1e-6) << i;
    EXPECT_NEAR(lvl.scale_h, g[i].scale_h, 1e-6) << i;
    EXPECT_NEAR(lvl.scale_w, g[i].scale_w, 1e-6) << i;
    EXPECT_EQ(lvl.channels.height, g[i].h) << i;
    EXPECT_EQ(lvl.channels.width, g[i].w) << i;
    EXPECT_EQ(lvl.channels.channels, g[i].c) << i;
    const double sum = level_sum(lvl);
    const double rel = std::fabs(sum - g[i].sum) / g[i].sum;
    std::printf("level %2d %c %4dx%-4d sum %.6f golden %.6f rel %.2g\n", i + 1, lvl.exact ? 'R' : 'A',
                lvl.channels.height, lvl.channels.width, sum, g[i].sum, rel);
    EXPECT_LE(rel, 0.005) << i;  // the requirement
    EXPECT_LE(rel, 1e-6) << i;   // regression guard (see the measurements above)
    (lvl.exact ? worst_exact : worst_approx) = std::max(lvl.exact ? worst_exact : worst_approx, rel);
  }
  std::printf("largest relative sum difference: exact %.2g, approximated %.2g\n", worst_exact, worst_approx);
}

// Every level's values, level after level.
std::vector<float> portable_pyramid_values(const test::RgbImage& img, std::vector<GoldenLevel>* sums) {
  ChannelConfig cc;
  cc.arithmetic = Arithmetic::kPortable;
  const PyramidConfig pc;
  std::vector<std::uint8_t> buf(Pyramid::arena_bytes(cc, pc, img.width, img.height));
  Arena arena(buf.data(), buf.size());
  Pyramid pyr;
  EXPECT_EQ(pyr.init(cc, pc, img.width, img.height, arena), Status::kOk);
  EXPECT_EQ(pyr.compute(img.view()), Status::kOk);
  std::vector<float> v;
  for (int i = 0; i < pyr.level_count(); ++i) {
    const ConstChannelPlanes& p = pyr.level(i).channels;
    for (int k = 0; k < p.channels; ++k)
      for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x) v.push_back(p.at(k, y, x));
    GoldenLevel g;
    g.exact = pyr.level(i).exact;
    g.sum = level_sum(pyr.level(i));
    sums->push_back(g);
  }
  return v;
}

TEST_P(PyramidGoldenPerIsa, PortableLevelSumsMatchToolboxAndScalar) {
  const std::vector<GoldenLevel> g = read_golden_levels();
  ASSERT_EQ(g.size(), 19u);
  test::RgbImage img;
  ASSERT_TRUE(test::read_ppm(test::data_path("golden/test640x480.ppm"), &img));
  std::vector<GoldenLevel> ours;
  const std::vector<float> values = portable_pyramid_values(img, &ours);
  ASSERT_EQ(ours.size(), 19u);
  double worst = 0;
  for (int i = 0; i < 19; ++i) {
    const double rel = std::fabs(ours[i].sum - g[i].sum) / g[i].sum;
    EXPECT_LE(rel, 0.005) << i;  // the requirement
    worst = std::max(worst, rel);
  }
  std::printf("portable: largest relative level-sum difference %.2g\n", worst);
  ASSERT_TRUE(force_isa(Isa::Scalar));
  std::vector<GoldenLevel> scalar_sums;
  const std::vector<float> scalar = portable_pyramid_values(img, &scalar_sums);
  ASSERT_EQ(values.size(), scalar.size());
  EXPECT_EQ(std::memcmp(values.data(), scalar.data(), values.size() * sizeof(float)), 0) << isa_name(GetParam());
}

INSTANTIATE_TEST_SUITE_P(EveryIsa, PyramidGoldenPerIsa, ::testing::ValuesIn(kAllIsas), test::isa_test_name);

}  // namespace
}  // namespace ubd
