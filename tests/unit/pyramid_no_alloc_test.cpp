// After init(), computing channels and the full pyramid of a 640x480 frame must not touch
// the heap (DESIGN.md section 7), on every ISA this CPU runs.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <vector>

#include "engine/channels/channels.h"
#include "engine/channels/pyramid.h"
#include "simd/isa.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/isa_under_test.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

using test::RestoreIsa;

TEST(PyramidNoAlloc, FullPyramidOf640x480AllocatesNothing) {
  test::RgbImage img;
  ASSERT_TRUE(test::read_ppm(test::data_path("golden/test640x480.ppm"), &img));
  const ChannelConfig cc;
  const PyramidConfig pc;
  std::vector<std::uint8_t> buf(Pyramid::arena_bytes(cc, pc, 640, 480));
  Arena arena(buf.data(), buf.size());
  Pyramid pyr;
  ASSERT_EQ(pyr.init(cc, pc, 640, 480, arena), Status::kOk);
  const ImageView view = img.view();
  {  // the counter is live in this binary
    test::AllocationScope probe;
    std::vector<int>* v = new std::vector<int>(3);
    delete v;
    ASSERT_GE(probe.allocations(), 1u);
  }
  RestoreIsa restore;
  for (Isa isa : kAllIsas) {
    if (!force_isa(isa)) continue;
    Status status = Status::kNotInitialised;
    test::AllocationScope scope;
    status = pyr.compute(view);
    const std::size_t allocations = scope.allocations();
    EXPECT_EQ(status, Status::kOk) << isa_name(isa);
    EXPECT_EQ(allocations, 0u) << isa_name(isa);
    EXPECT_EQ(pyr.level_count(), 19) << isa_name(isa);
  }
}

TEST(PyramidNoAlloc, ChannelsWithEveryChannelSetAllocateNothing) {
  test::RgbImage img;
  ASSERT_TRUE(test::read_ppm(test::data_path("golden/test640x480.ppm"), &img));
  ChannelConfig cc;
  cc.lbp = true;
  std::vector<std::uint8_t> buf(ChannelComputer::arena_bytes(cc, 640, 480));
  Arena arena(buf.data(), buf.size());
  ChannelComputer chn;
  ASSERT_EQ(chn.init(cc, 640, 480, arena), Status::kOk);
  ChannelPlanes out;
  test::AllocationScope scope;
  const Status status = chn.compute(img.view(), &out);
  const std::size_t allocations = scope.allocations();
  EXPECT_EQ(status, Status::kOk);
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(out.channels, 11);
}

TEST(PyramidNoAlloc, ArenaBytesIsExactlyWhatInitUses) {
  const ChannelConfig cc;
  const PyramidConfig pc;
  const std::size_t bytes = Pyramid::arena_bytes(cc, pc, 640, 480);
  std::printf("pyramid arena for 640x480: %zu bytes\n", bytes);
  std::vector<std::uint8_t> buf(bytes + Arena::kAlign);
  // An aligned start: the alignment slack inside arena_bytes() is then unused.
  const std::size_t skip = (Arena::kAlign - reinterpret_cast<std::uintptr_t>(buf.data()) % Arena::kAlign) %
                           Arena::kAlign;
  Arena arena(buf.data() + skip, bytes);
  Pyramid pyr;
  ASSERT_EQ(pyr.init(cc, pc, 640, 480, arena), Status::kOk);
  EXPECT_EQ(arena.used() + Arena::kAlign, bytes);
  // One byte less than the layout needs is refused.
  Arena tight(buf.data() + skip, bytes - Arena::kAlign - 1);
  Pyramid refused;
  EXPECT_EQ(refused.init(cc, pc, 640, 480, tight), Status::kArenaTooSmall);
}

}  // namespace
}  // namespace ubd
