// The pyramid resamples its scale-1/2 image from the converted frame and the smaller
// octaves' images from it (chnsPyramid), in strips of rows. This test holds every exact level
// to the straightforward computation with the scalar kernels (the frame converted whole, the
// scale-1/2 image resampled whole from it, the smaller octaves' images resampled whole from
// that, whole-frame channels, post-smoothing), BIT FOR BIT, on every ISA this CPU runs: the reference for any change to
// how or when the scale-1/2 image is made (pyramid_streamed_test covers the levels above 1/2).
// The scale list's nudging keeps a level of scale exactly 1/2 only where no other candidate
// puts both sides nearer to multiples of shrink: for sides that are multiples of shrink, only
// an exact 2:1 shrink; 641x479 keeps it (to 320x240, not 2:1, after a streamed scale 1),
// while 322x242, 100x60 and 644x484 have none and resample every exact level from the frame,
// which the test checks as well.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "engine/channels/pyramid.h"
#include "engine/channels/pyramid_scales.h"
#include "simd/isa.h"
#include "tests/support/isa_under_test.h"
#include "tests/support/test_data.h"
#include "tests/unit/pyramid_whole_frame.h"

namespace ubd {
namespace {

using test::RestoreIsa;

using test::resample_whole;
using test::round_cells;
using test::textured_image;

struct Case {
  std::string name;
  ChannelConfig channels;
  PyramidConfig pyramid;
  int width, height;
  bool has_half;  // an exact level of scale exactly 1/2 (see the nudging above)
};

PyramidConfig small_model() {
  PyramidConfig p;
  p.min_h = 16;  // levels down to 4 cells, so that small frames have a scale-1/2 level
  p.min_w = 16;
  return p;
}

std::vector<Case> cases() {
  std::vector<Case> list;
  ChannelConfig lbp;  // a grey plane beside the colour planes
  lbp.lbp = true;
  // The first exact level is the frame itself, the next one scale 1/2 (an exact 2:1 shrink).
  list.push_back({"default_640x480", ChannelConfig{}, small_model(), 640, 480, true});
  list.push_back({"lbp_648x488", lbp, small_model(), 648, 488, true});
  PyramidConfig one_per_octave = small_model();  // every level exact, each octave from the one above
  one_per_octave.per_octave = 1;
  one_per_octave.approx = 0;
  list.push_back({"one_per_octave_320x240", ChannelConfig{}, one_per_octave, 320, 240, true});
  ChannelConfig shrink2;
  shrink2.shrink = 2;
  list.push_back({"shrink2_204x124", shrink2, small_model(), 204, 124, true});
  // Other exact levels first: an upsampled octave, levels streamed between scales 1 and 1/2.
  PyramidConfig up = small_model();
  up.octave_up = 1;
  list.push_back({"octave_up_160x120", ChannelConfig{}, up, 160, 120, true});
  PyramidConfig all_exact = small_model();
  all_exact.approx = 0;
  list.push_back({"all_exact_160x120", lbp, all_exact, 160, 120, true});
  // Scale 1 streamed (sides not multiples of shrink), then 641x479 -> 320x240 (not 2:1).
  list.push_back({"default_641x479", ChannelConfig{}, small_model(), 641, 479, true});
  // No level of scale 1/2 (sides at 1/2 off the shrink grid).
  list.push_back({"lbp_322x242", lbp, small_model(), 322, 242, false});
  list.push_back({"default_100x60", ChannelConfig{}, small_model(), 100, 60, false});
  list.push_back({"lbp_644x484", lbp, small_model(), 644, 484, false});
  return list;
}

// The exact levels' images as chnsPyramid makes them: resampled whole from the converted
// frame down to scale 1/2, below it from the scale-1/2 image (with approximations or one
// scale per octave), then channels and post-smoothing; compared with the pyramid's levels.
void expect_exact_levels_equal_whole_image_computation(const Case& tc, const test::RgbImage& img, Pyramid& pyr,
                                                       Isa isa) {
  const ChannelConfig& cc = tc.channels;
  const PyramidConfig& pc = tc.pyramid;
  const int shrink = cc.shrink;
  const ChannelKernels& spec = channel_kernels_for(Isa::Scalar);  // the reference's kernels
  const int pad_h = round_cells(pc.pad_h, shrink), pad_w = round_cells(pc.pad_w, shrink);
  PyramidScale scales[PyramidConfig::kMaxLevels];
  const int n = pyramid_scales(tc.height, tc.width, shrink, pc, scales, PyramidConfig::kMaxLevels);
  ASSERT_EQ(pyr.level_count(), n) << tc.name;
  const test::Converted frame = test::convert(img.view(), cc);
  test::Converted half;
  bool has_half = false;   // an exact level of scale 1/2
  bool from_half = false;  // the levels below scale 1/2 are resampled from the scale-1/2 image
  int checked = 0, below_half = 0;
  for (int i = 0; i < n; ++i) {
    if (!scales[i].exact) continue;
    const ConstChannelPlanes& got = pyr.level(i).channels;
    const int rows = got.height - 2 * pad_h, cols = got.width - 2 * pad_w;
    const int w1 = cols * shrink, h1 = rows * shrink;
    ASSERT_EQ(h1, round_cells(tc.height * scales[i].scale, shrink) * shrink) << tc.name << " level " << i;
    const bool resampled = w1 != tc.width || h1 != tc.height;
    const test::Converted image = !resampled
                                      ? frame
                                      : resample_whole(spec, from_half && scales[i].scale < 0.5 ? half : frame, w1, h1);
    if (scales[i].scale == 0.5) {
      has_half = true;
      if (pc.approx > 0 || pc.per_octave == 1) {
        half = image;
        from_half = true;
      }
    }
    below_half += from_half && scales[i].scale < 0.5 ? 1 : 0;
    ASSERT_NO_FATAL_FAILURE(test::expect_level_equals_whole_frame(spec, cc, image.view(), got, pad_h, pad_w,
                                                                  std::string(tc.name) + " on " + isa_name(isa) +
                                                                      ": level " + std::to_string(i) + " (scale " +
                                                                      std::to_string(scales[i].scale) + ")"));
    ++checked;
  }
  EXPECT_GE(checked, 2) << tc.name;
  EXPECT_EQ(has_half, tc.has_half) << tc.name << ": an exact level of scale 1/2 or not";
  if (from_half) {
    EXPECT_GE(below_half, 1) << tc.name << ": no exact level below scale 1/2";
  }
}

TEST(PyramidHalfScale, ExactLevelsEqualWholeImageComputation) {
  RestoreIsa restore;
  for (const Case& tc : cases()) {
    const test::RgbImage img = textured_image(tc.width, tc.height);
    std::vector<std::uint8_t> buf(Pyramid::arena_bytes(tc.channels, tc.pyramid, tc.width, tc.height));
    Arena arena(buf.data(), buf.size());
    Pyramid pyr;
    ASSERT_EQ(pyr.init(tc.channels, tc.pyramid, tc.width, tc.height, arena), Status::kOk) << tc.name;
    for (Isa isa : kAllIsas) {
      if (!force_isa(isa)) continue;
      ASSERT_EQ(pyr.compute(img.view()), Status::kOk) << tc.name;
      expect_exact_levels_equal_whole_image_computation(tc, img, pyr, isa);
    }
  }
}

// The same for a frame after one of another size (the plan and the scale-1/2 image are
// remade for each size; rows of the larger frame's planes must not leak into it).
TEST(PyramidHalfScale, SmallerFrameAfterALargerOneEqualsWholeImageComputation) {
  RestoreIsa restore;
  const Case large{"default_640x480", ChannelConfig{}, small_model(), 640, 480, true};
  const Case small{"default_160x120_after_640x480", ChannelConfig{}, small_model(), 160, 120, true};
  const test::RgbImage large_img = textured_image(large.width, large.height);
  const test::RgbImage small_img = textured_image(small.width, small.height);
  std::vector<std::uint8_t> buf(Pyramid::arena_bytes(large.channels, large.pyramid, large.width, large.height));
  Arena arena(buf.data(), buf.size());
  Pyramid pyr;
  ASSERT_EQ(pyr.init(large.channels, large.pyramid, large.width, large.height, arena), Status::kOk);
  for (Isa isa : kAllIsas) {
    if (!force_isa(isa)) continue;
    ASSERT_EQ(pyr.compute(large_img.view()), Status::kOk);
    ASSERT_EQ(pyr.compute(small_img.view()), Status::kOk);
    expect_exact_levels_equal_whole_image_computation(small, small_img, pyr, isa);
  }
}

}  // namespace
}  // namespace ubd
