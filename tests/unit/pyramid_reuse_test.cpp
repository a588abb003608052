// The pyramid keeps what depends only on the frame size from one frame to the next (the
// scale list, the approximated levels' axes and energy factors, the zero borders of the
// levels: engine/channels/level_plan.h). This test runs one pyramid through a sequence of
// frames that changes content, size and size back, and holds every level of every frame,
// borders included, BIT FOR BIT to a fresh pyramid computing that frame alone, on every ISA.
// The arenas start as 0xFF bytes (NaNs), not zeros: a border left unwritten shows.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "engine/channels/pyramid.h"
#include "simd/isa.h"
#include "tests/support/forced_isa_test.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

constexpr int kMaxW = 640, kMaxH = 480;

// The borders survive between frames only because nobody else writes the level planes.
static_assert(std::is_same_v<decltype(std::declval<const PyramidLevel&>().channels.data), const float*>,
              "the pyramid hands out its level planes read only");

using Frame = test::RgbImage;

// The top-left w x h of the checked-in 640x480 image, its pixels optionally scrambled
// (other content, same size).
Frame crop_of_sample(int w, int h, unsigned scramble_seed) {
  Frame f = test::sample_crop(w, h);
  if (scramble_seed != 0) {
    std::mt19937 rng(scramble_seed);
    for (std::uint8_t& p : f.pixels) p = static_cast<std::uint8_t>(p ^ (rng() & 0x3f));
  }
  return f;
}

struct Pyr {
  std::vector<std::uint8_t> memory;
  Arena arena;
  Pyramid pyramid;
  Pyr()
      : memory(Pyramid::arena_bytes(ChannelConfig{}, PyramidConfig{}, kMaxW, kMaxH), 0xFF),
        arena(memory.data(), memory.size()) {
    EXPECT_EQ(pyramid.init(ChannelConfig{}, PyramidConfig{}, kMaxW, kMaxH, arena), Status::kOk);
  }
};

// Every level of `got` equals `want` bit for bit, padded borders included.
void expect_same_levels(const Pyramid& got, const Pyramid& want, const std::string& what) {
  ASSERT_EQ(got.level_count(), want.level_count()) << what;
  for (int i = 0; i < want.level_count(); ++i) {
    const ConstChannelPlanes& g = got.level(i).channels;
    const ConstChannelPlanes& w = want.level(i).channels;
    ASSERT_EQ(g.width, w.width) << what << " level " << i;
    ASSERT_EQ(g.height, w.height) << what << " level " << i;
    ASSERT_EQ(g.channels, w.channels) << what << " level " << i;
    const std::size_t floats = w.channel_stride * static_cast<std::size_t>(w.channels);
    ASSERT_EQ(std::memcmp(g.data, w.data, floats * sizeof(float)), 0) << what << " level " << i;
  }
}

class PyramidReuse : public test::ForcedIsaTest {};

TEST_P(PyramidReuse, SequenceOfFramesEqualsFreshPyramids) {
  const Frame frames[] = {
      crop_of_sample(640, 480, 0),  crop_of_sample(640, 480, 7),  // same size, new content
      crop_of_sample(501, 373, 0),                                // smaller, not multiples of shrink
      crop_of_sample(640, 480, 11),                               // back to the first size
      crop_of_sample(640, 480, 0),
  };
  Pyr streaming;
  int frame_index = 0;
  for (const Frame& f : frames) {
    const std::string what = "frame " + std::to_string(frame_index++) + " (" + std::to_string(f.width) + "x" +
                             std::to_string(f.height) + ")";
    ASSERT_EQ(streaming.pyramid.compute(f.view()), Status::kOk) << what;
    Pyr fresh;
    ASSERT_EQ(fresh.pyramid.compute(f.view()), Status::kOk) << what;
    expect_same_levels(streaming.pyramid, fresh.pyramid, what);
  }
}

// Frames that fail (too small for any level) leave nothing stale behind: the same failure
// again (the kept plan is not taken for a valid one), then a good frame of the earlier size.
TEST_P(PyramidReuse, FailedFramesInBetween) {
  const Frame big = crop_of_sample(640, 480, 3);
  const Frame tiny = crop_of_sample(20, 20, 0);
  Pyr streaming;
  ASSERT_EQ(streaming.pyramid.compute(big.view()), Status::kOk);
  for (int twice = 0; twice < 2; ++twice) {
    EXPECT_EQ(streaming.pyramid.compute(tiny.view()), Status::kFrameTooSmall) << twice;
    EXPECT_EQ(streaming.pyramid.level_count(), 0) << twice;
  }
  ASSERT_EQ(streaming.pyramid.compute(big.view()), Status::kOk);
  Pyr fresh;
  ASSERT_EQ(fresh.pyramid.compute(big.view()), Status::kOk);
  expect_same_levels(streaming.pyramid, fresh.pyramid, "after failed frames");
}

INSTANTIATE_TEST_SUITE_P(EveryIsa, PyramidReuse, ::testing::ValuesIn(kAllIsas), test::isa_test_name);

}  // namespace
}  // namespace ubd
