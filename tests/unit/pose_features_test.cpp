// Engine pose features: crop geometry, mirror symmetry, HOG orientation bins, ACF variants
// through the channel computer, exact arena sizing, no allocation per box, bad boxes.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/pose/crop_resize.h"
#include "engine/pose/hog_features.h"
#include "engine/pose/pose_features.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/pose_images.h"

namespace ubd {
namespace {

using GreyImage = test::PixelImage;
using test::mirrored;

GreyImage random_image(int w, int h, unsigned seed) { return test::lcg_noise_image(w, h, PixelFormat::kGray8, seed); }

std::vector<PoseFeatureSpec> all_specs() {
  std::vector<PoseFeatureSpec> v{{PoseFeatureKind::kHog, false}};
  for (bool ms : {false, true})
    for (int k = 1; k < kPoseFeatureKindCount; ++k) v.push_back({static_cast<PoseFeatureKind>(k), ms});
  return v;
}

TEST(PoseCrop, IdentityBoxReproducesTheImage) {
  const GreyImage g = random_image(64, 64, 1);
  std::vector<std::uint8_t> out(64 * 64);
  ASSERT_EQ(crop_resize_grey(g.view(), Box{0, 0, 64, 64}, 64, out.data()), Status::kOk);
  EXPECT_EQ(out, g.px);
}

TEST(PoseCrop, HalfSizeBoxSamplesBetweenPixels) {
  // A 2x upsampling of a horizontal ramp: sample j sits at x = (j + 0.5) / 2 - 0.5 + x0.
  GreyImage g{32, 8, std::vector<std::uint8_t>(32 * 8)};
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 32; ++x) g.px[y * 32 + x] = static_cast<std::uint8_t>(8 * x);
  std::vector<std::uint8_t> out(16 * 16);
  ASSERT_EQ(crop_resize_grey(g.view(), Box{8, 0, 8, 8}, 16, out.data()), Status::kOk);
  for (int j = 1; j < 15; ++j) EXPECT_NEAR(out[3 * 16 + j], 8 * (8 + (j + 0.5) / 2 - 0.5), 0.51) << j;
}

TEST(PoseCrop, ColourFramesUseTheLumaWeights) {
  std::vector<std::uint8_t> rgb = {200, 100, 50};
  const ImageView v{rgb.data(), 1, 1, 3, PixelFormat::kRgb8};
  const ImageView b{rgb.data(), 1, 1, 3, PixelFormat::kBgr8};
  std::uint8_t out = 0;
  // The box may poke out of a 1x1 frame by less than half its area: only the border is read.
  ASSERT_EQ(validate_pose_box(v, Box{0, 0, 1, 1}), Status::kBadBox) << "below the minimum side";
  std::vector<std::uint8_t> big(16 * 16 * 3);
  for (std::size_t i = 0; i < big.size(); i += 3) big[i] = 200, big[i + 1] = 100, big[i + 2] = 50;
  const ImageView bv{big.data(), 16, 16, 48, PixelFormat::kRgb8};
  const ImageView bb{big.data(), 16, 16, 48, PixelFormat::kBgr8};
  ASSERT_EQ(crop_resize_grey(bv, Box{0, 0, 16, 16}, 1, &out), Status::kOk);
  EXPECT_EQ(out, static_cast<int>(0.299 * 200 + 0.587 * 100 + 0.114 * 50 + 0.5));
  ASSERT_EQ(crop_resize_grey(bb, Box{0, 0, 16, 16}, 1, &out), Status::kOk);
  EXPECT_EQ(out, static_cast<int>(0.299 * 50 + 0.587 * 100 + 0.114 * 200 + 0.5));
  (void)b;
}

TEST(PoseCrop, RejectsBadBoxes) {
  const GreyImage g = random_image(100, 80, 2);
  std::vector<std::uint8_t> out(64 * 64);
  EXPECT_EQ(crop_resize_grey(g.view(), Box{200, 10, 30, 30}, 64, out.data()), Status::kBadBox) << "outside";
  EXPECT_EQ(crop_resize_grey(g.view(), Box{-25, 10, 30, 30}, 64, out.data()), Status::kBadBox) << "mostly outside";
  EXPECT_EQ(crop_resize_grey(g.view(), Box{10, 10, 4, 30}, 64, out.data()), Status::kBadBox) << "tiny";
  EXPECT_EQ(crop_resize_grey(g.view(), Box{10, 10, NAN, 30}, 64, out.data()), Status::kBadBox) << "NaN";
  EXPECT_EQ(crop_resize_grey(g.view(), Box{10, 10, -30, 30}, 64, out.data()), Status::kBadBox) << "negative";
  EXPECT_EQ(crop_resize_grey(g.view(), Box{-5, -5, 30, 30}, 64, out.data()), Status::kOk) << "slightly outside";
  EXPECT_EQ(crop_resize_grey(g.view(), Box{10, 10, 30, 30}, 64, nullptr), Status::kNullPointer);
  ImageView bad = g.view();
  bad.stride = 10;
  EXPECT_EQ(crop_resize_grey(bad, Box{10, 10, 30, 30}, 64, out.data()), Status::kBadStride);
}

TEST(PoseHog, VerticalEdgeVotesForTheHorizontalGradientBins) {
  std::vector<std::uint8_t> crop(64 * 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) crop[y * 64 + x] = x < 32 ? 0 : 255;
  std::vector<float> scratch(kHogScratchFloats), h(756);
  compute_multilevel_hog(crop.data(), scratch.data(), h.data());
  // Gradient along +x: orientation 0, which lies halfway between bin 8 (centre 170 deg) and
  // bin 0 (centre 10 deg) after wrapping, so those two bins share the vote equally.
  const int cell = 3 * 8 + 3;  // level 0, row 3, column 3 (x 24..31 holds the edge at 31|32)
  const float* c = h.data() + cell * 9;
  EXPECT_GT(c[0], 0.5f);
  EXPECT_NEAR(c[0], c[8], 1e-5f);
  for (int b = 1; b < 8; ++b) EXPECT_EQ(c[b], 0.0f) << b;
  // A flat cell stays zero.
  for (int b = 0; b < 9; ++b) EXPECT_EQ(h[0 * 9 + b], 0.0f);
}

TEST(PoseFeatures, EverySetHasItsDimsUnitNormAndNoAllocation) {
  const GreyImage g = random_image(160, 120, 3);
  for (const PoseFeatureSpec& spec : all_specs()) {
    const std::size_t bytes = PoseFeatureExtractor::arena_bytes(spec);
    ASSERT_GT(bytes, 0u);
    std::vector<std::uint8_t> buf(bytes);
    Arena arena(buf.data(), buf.size());
    PoseFeatureExtractor fx;
    ASSERT_EQ(fx.init(spec, arena), Status::kOk) << pose_feature_name(spec);
    EXPECT_EQ(arena.used(), PoseFeatureExtractor::layout_bytes(spec)) << "measured size is exact";
    ASSERT_EQ(fx.dims(), pose_feature_dims(spec));
    std::vector<float> y(fx.dims(), -1.0f);
    test::AllocationScope scope;
    ASSERT_EQ(fx.compute(g.view(), Box{30.5f, 20.25f, 57.3f, 57.3f}, y.data()), Status::kOk) << pose_feature_name(spec);
    EXPECT_EQ(scope.allocations(), 0u) << pose_feature_name(spec);
    double ss = 0;
    for (float v : y) {
      ASSERT_TRUE(std::isfinite(v));
      ss += static_cast<double>(v) * v;
    }
    EXPECT_NEAR(ss, 1.0, 1e-4) << pose_feature_name(spec);
    // A smaller arena is refused, not overrun.
    std::vector<std::uint8_t> small(bytes / 2);
    Arena tight(small.data(), small.size());
    PoseFeatureExtractor fx2;
    EXPECT_NE(fx2.init(spec, tight), Status::kOk) << pose_feature_name(spec);
  }
}

TEST(PoseFeatures, MirroredFrameGivesTheFlippedCropsFeatures) {
  // Mirroring a training crop offline must equal classifying the mirrored scene.
  const GreyImage g = random_image(120, 100, 4), m = mirrored(g);
  const Box box{20.0f, 15.0f, 48.0f, 48.0f};
  const Box mbox{120.0f - box.x - box.w, box.y, box.w, box.h};
  const PoseFeatureSpec spec{PoseFeatureKind::kGreyGmHog, true};
  std::vector<std::uint8_t> buf(PoseFeatureExtractor::arena_bytes(spec));
  Arena arena(buf.data(), buf.size());
  PoseFeatureExtractor fx;
  ASSERT_EQ(fx.init(spec, arena), Status::kOk);
  std::vector<float> a(fx.dims()), b(fx.dims());
  ASSERT_EQ(fx.compute(g.view(), box, a.data()), Status::kOk);
  std::vector<std::uint8_t> crop(fx.last_crop(), fx.last_crop() + 64 * 64), flipped(64 * 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) flipped[y * 64 + x] = crop[y * 64 + 63 - x];
  ASSERT_EQ(fx.compute(m.view(), mbox, b.data()), Status::kOk);
  EXPECT_EQ(std::vector<std::uint8_t>(fx.last_crop(), fx.last_crop() + 64 * 64), flipped);
}

TEST(PoseFeatures, FlatCropGivesStructurelessFeaturesAndErrorsAreReported) {
  const PoseFeatureSpec spec{PoseFeatureKind::kGmHog, false};
  std::vector<std::uint8_t> buf(PoseFeatureExtractor::arena_bytes(spec));
  Arena arena(buf.data(), buf.size());
  PoseFeatureExtractor fx;
  std::vector<float> y(pose_feature_dims(spec), 1.0f);
  std::vector<std::uint8_t> flat(64 * 64, 128);
  EXPECT_EQ(fx.compute_from_crop(flat.data(), y.data()), Status::kNotInitialised);
  ASSERT_EQ(fx.init(spec, arena), Status::kOk);
  ASSERT_EQ(fx.compute_from_crop(flat.data(), y.data()), Status::kOk);
  // No structure: every channel is constant over its 16x16 cells (the channel code's
  // square-root approximation leaves a tiny non-zero magnitude, so not necessarily zero).
  for (int k = 0; k < 7; ++k)
    for (int i = 1; i < 256; ++i) {
      ASSERT_TRUE(std::isfinite(y[k * 256 + i]));
      EXPECT_NEAR(y[k * 256 + i], y[k * 256], 1e-6f) << "channel " << k;
    }
  const GreyImage g = random_image(50, 50, 5);
  EXPECT_EQ(fx.compute(g.view(), Box{100, 100, 20, 20}, y.data()), Status::kBadBox);
  EXPECT_EQ(fx.compute(g.view(), Box{10, 10, 20, 20}, nullptr), Status::kNullPointer);
  PoseFeatureExtractor bad;
  EXPECT_EQ(bad.init(PoseFeatureSpec{PoseFeatureKind::kHog, true}, arena), Status::kBadConfig);
}

}  // namespace
}  // namespace ubd
