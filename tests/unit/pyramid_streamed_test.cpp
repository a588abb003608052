// The pyramid does not hold the images of its exact levels whole when they are resampled
// from the frame (scale 1 of a frame whose sides are not multiples of shrink, the
// upsampled octaves, every level when approx = 0): the channel computer asks for a strip of
// rows at a time and the pyramid resamples just those rows. This test holds such levels to
// the straightforward computation with the scalar kernels (the frame's planes resampled
// whole, whole-frame channels, post-smoothing), BIT FOR BIT, on every ISA this CPU runs.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "engine/channels/pyramid.h"
#include "simd/isa.h"
#include "tests/support/isa_under_test.h"
#include "tests/support/test_data.h"
#include "tests/unit/pyramid_whole_frame.h"

namespace ubd {
namespace {

using test::RestoreIsa;

using test::resample_whole;
using test::round_cells;

struct Case {
  std::string name;
  ChannelConfig channels;
  PyramidConfig pyramid;
  int width, height;
};

std::vector<Case> cases() {
  std::vector<Case> list;
  list.push_back({"default_639x479", ChannelConfig{}, PyramidConfig{}, 639, 479});
  list.push_back({"default_645x482", ChannelConfig{}, PyramidConfig{}, 645, 482});
  ChannelConfig lbp;
  lbp.lbp = true;
  list.push_back({"lbp_331x250", lbp, PyramidConfig{}, 331, 250});
  ChannelConfig gray;
  gray.color = ColorMode::kGray;
  gray.lbp = true;
  PyramidConfig all_exact;
  all_exact.approx = 0;
  list.push_back({"gray_lbp_all_exact_333x245", gray, all_exact, 333, 245});
  PyramidConfig up;
  up.octave_up = 1;
  list.push_back({"octave_up_161x243", ChannelConfig{}, up, 161, 243});
  return list;
}

TEST(PyramidStreamed, ExactLevelsResampledFromTheFrameEqualWholeImageComputation) {
  RestoreIsa restore;
  for (const Case& tc : cases()) {
    const ChannelConfig& cc = tc.channels;
    const PyramidConfig& pc = tc.pyramid;
    const ChannelKernels& spec = channel_kernels_for(Isa::Scalar);  // the reference's kernels
    const test::RgbImage img = test::textured_image(tc.width, tc.height);
    std::vector<std::uint8_t> buf(Pyramid::arena_bytes(cc, pc, tc.width, tc.height));
    Arena arena(buf.data(), buf.size());
    Pyramid pyr;
    ASSERT_EQ(pyr.init(cc, pc, tc.width, tc.height, arena), Status::kOk) << tc.name;
    const int shrink = cc.shrink;
    const int pad_h = round_cells(pc.pad_h, shrink), pad_w = round_cells(pc.pad_w, shrink);
    for (Isa isa : kAllIsas) {
      if (!force_isa(isa)) continue;
      ASSERT_EQ(pyr.compute(img.view()), Status::kOk) << tc.name;
      const test::Converted frame = test::convert(img.view(), cc);
      int checked = 0, streamed = 0;
      for (int i = 0; i < pyr.level_count(); ++i) {
        const PyramidLevel& level = pyr.level(i);
        // Levels resampled from the frame: above 1/2, or all of them without approximation.
        if (!level.exact || (level.scale < 0.5f && pc.approx > 0)) continue;
        const ConstChannelPlanes& got = level.channels;
        const int rows = got.height - 2 * pad_h, cols = got.width - 2 * pad_w;
        const int w1 = cols * shrink, h1 = rows * shrink;
        const bool resampled = w1 != tc.width || h1 != tc.height;
        const test::Converted image = resampled ? resample_whole(spec, frame, w1, h1) : frame;
        ASSERT_NO_FATAL_FAILURE(test::expect_level_equals_whole_frame(spec, cc, image.view(), got, pad_h, pad_w,
                                                                      std::string(tc.name) + " on " + isa_name(isa) +
                                                                          ": level " + std::to_string(i) + " (scale " +
                                                                          std::to_string(level.scale) + ")"));
        ++checked;
        streamed += resampled ? 1 : 0;
      }
      EXPECT_GE(streamed, 1) << tc.name << ": no level took the streamed path";
      EXPECT_GE(checked, 1) << tc.name;
    }
  }
}

}  // namespace
}  // namespace ubd
