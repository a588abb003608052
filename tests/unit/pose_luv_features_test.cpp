// The colour option of the pose features ("+luv", pose_feature_set.h): the BGR crop samples
// like the grey crop, the LUV block has the documented size and is centred per channel,
// mirroring the scene mirrors the block, a grey-only call is refused, and nothing allocates.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/pose/crop_resize.h"
#include "engine/pose/pose_features.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/in_arena.h"
#include "tests/support/pose_images.h"

namespace ubd {
namespace {

using BgrImage = test::PixelImage;
using test::mirrored;

BgrImage random_bgr(int w, int h, unsigned seed) { return test::lcg_noise_image(w, h, PixelFormat::kBgr8, seed); }

TEST(PoseLuv, DimsAndNames) {
  const PoseFeatureSpec ms{PoseFeatureKind::kGmHog, true, 1.0f}, single{PoseFeatureKind::kGmHog, false, 0.5f};
  EXPECT_EQ(pose_feature_dims(ms), 2352 + 3 * 336);
  EXPECT_EQ(pose_feature_dims(single), 1792 + 3 * 256);
  EXPECT_STREQ(pose_feature_name(ms), "ms-a+luv");
  PoseFeatureSpec back;
  ASSERT_TRUE(parse_pose_feature_name("ms-c+luv", &back));
  EXPECT_EQ(back.kind, PoseFeatureKind::kGreyGmHogLbp);
  EXPECT_TRUE(back.multiscale && back.luv());
  EXPECT_FALSE(parse_pose_feature_name("hog+luv", &back)) << "HOG has no colour variant";
  EXPECT_FALSE(pose_feature_spec_valid({PoseFeatureKind::kGmHog, true, NAN}));
}

TEST(PoseLuv, ColourCropSamplesLikeTheGreyCrop) {
  const BgrImage b = random_bgr(90, 70, 3);
  const Box box{10.3f, 5.7f, 41.0f, 41.0f};
  std::vector<std::uint8_t> grey(64 * 64), bgr(64 * 64 * 3);
  ASSERT_EQ(crop_resize_grey(b.view(), box, 64, grey.data()), Status::kOk);
  ASSERT_EQ(crop_resize_bgr(b.view(), box, 64, bgr.data()), Status::kOk);
  for (int i = 0; i < 64 * 64; ++i) {
    // Luma of the interpolated colours = interpolated luma, up to the two roundings.
    const float luma = 0.114f * bgr[3 * i] + 0.587f * bgr[3 * i + 1] + 0.299f * bgr[3 * i + 2];
    ASSERT_NEAR(luma, grey[i], 1.01f) << i;
  }
  // A grey frame gives B = G = R = the grey crop.
  std::vector<std::uint8_t> g(90 * 70);
  for (std::size_t i = 0; i < g.size(); ++i) g[i] = b.px[3 * i];
  const ImageView gv{g.data(), 90, 70, 90, PixelFormat::kGray8};
  ASSERT_EQ(crop_resize_grey(gv, box, 64, grey.data()), Status::kOk);
  ASSERT_EQ(crop_resize_bgr(gv, box, 64, bgr.data()), Status::kOk);
  for (int i = 0; i < 64 * 64; ++i)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(bgr[3 * i + c], grey[i]);
  EXPECT_EQ(crop_resize_bgr(gv, Box{500, 0, 20, 20}, 64, bgr.data()), Status::kBadBox);
  EXPECT_EQ(crop_resize_bgr(gv, box, 64, nullptr), Status::kNullPointer);
}

TEST(PoseLuv, BlockIsCentredWeightedAndMirrors) {
  const BgrImage b = random_bgr(120, 100, 8), m = mirrored(b);
  const Box box{20.0f, 15.0f, 48.0f, 48.0f}, mbox{120.0f - 20.0f - 48.0f, 15.0f, 48.0f, 48.0f};
  for (float weight : {1.0f, 3.0f}) {
    const PoseFeatureSpec spec{PoseFeatureKind::kGmHog, true, weight};
    test::InArena<PoseFeatureExtractor> fx;
    ASSERT_EQ(fx.init(spec), Status::kOk);
    EXPECT_EQ(fx.arena_used() + Arena::kAlign, fx.arena_memory_bytes())
        << "arena_bytes is exact (plus the alignment slack)";
    std::vector<float> y(fx.dims()), ym(fx.dims());
    {
      test::AllocationScope scope;
      ASSERT_EQ(fx.compute(b.view(), box, y.data()), Status::kOk);
      EXPECT_EQ(scope.allocations(), 0u);
    }
    ASSERT_NE(fx.last_colour_crop(), nullptr);
    ASSERT_EQ(fx.compute(m.view(), mbox, ym.data()), Status::kOk);
    double norm = 0, luv_energy = 0;
    for (float v : y) norm += static_cast<double>(v) * v;
    EXPECT_NEAR(norm, 1.0, 1e-5);
    // Block layout: scale (16x16, 8x8, 4x4 cells), channel; every (scale, channel) sums to 0.
    const float* luv = y.data() + 2352;
    const float* luv_m = ym.data() + 2352;
    for (int level = 0, at = 0; level < 3; ++level) {
      const int cells = 16 >> level;
      for (int k = 0; k < 3; ++k, at += cells * cells) {
        double sum = 0;
        for (int i = 0; i < cells * cells; ++i) sum += luv[at + i], luv_energy += luv[at + i] * luv[at + i];
        EXPECT_NEAR(sum, 0.0, 1e-4) << "level " << level << " channel " << k;
        // The mirrored scene's block is the block mirrored cell by cell.
        for (int r = 0; r < cells; ++r)
          for (int c = 0; c < cells; ++c)
            ASSERT_NEAR(luv_m[at + r * cells + c], luv[at + r * cells + cells - 1 - c], 2e-4f) << level << " " << k;
      }
    }
    EXPECT_GT(luv_energy, 1e-4) << "a random colour image has colour structure";
    std::vector<std::uint8_t> grey(64 * 64, 100);
    EXPECT_EQ(fx.compute_from_crop(grey.data(), y.data()), Status::kBadConfig) << "colour sets need the colour crop";
    EXPECT_EQ(fx.compute_from_crops(grey.data(), nullptr, y.data()), Status::kNullPointer);
    // Re-initialised with a grey set, no colour block is left behind.
    const PoseFeatureSpec grey_spec{PoseFeatureKind::kGmHog, true};
    std::vector<std::uint8_t> buf2(PoseFeatureExtractor::arena_bytes(grey_spec));
    Arena arena2(buf2.data(), buf2.size());
    ASSERT_EQ(fx.init(grey_spec, arena2), Status::kOk);
    EXPECT_EQ(fx.last_colour_crop(), nullptr);
    EXPECT_EQ(fx.dims(), 2352);
  }
}

TEST(PoseLuv, WeightScalesTheBlockAgainstTheGreyPart) {
  const BgrImage b = random_bgr(80, 80, 12);
  const Box box{8.0f, 8.0f, 60.0f, 60.0f};
  float ratio[2];
  int i = 0;
  for (float weight : {1.0f, 2.0f}) {
    const PoseFeatureSpec spec{PoseFeatureKind::kGmHog, false, weight};
    test::InArena<PoseFeatureExtractor> fx;
    ASSERT_EQ(fx.init(spec), Status::kOk);
    std::vector<float> y(fx.dims());
    ASSERT_EQ(fx.compute(b.view(), box, y.data()), Status::kOk);
    double grey = 0, colour = 0;
    for (int d = 0; d < 1792; ++d) grey += y[d] * y[d];
    for (int d = 1792; d < fx.dims(); ++d) colour += y[d] * y[d];
    ratio[i++] = static_cast<float>(std::sqrt(colour / grey));
  }
  EXPECT_NEAR(ratio[1] / ratio[0], 2.0f, 1e-3f);
}

}  // namespace
}  // namespace ubd
