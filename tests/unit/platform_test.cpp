// platform/: arena layout and measuring mode, clock, file mapping, ISA selection.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "platform/arena.h"
#include "platform/clock.h"
#include "platform/cpu_features.h"
#include "platform/file_map.h"
#include "simd/isa.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

// Read during this file's static initialisation, which runs before simd/isa.cpp's (the test
// object comes first in the link): the ISA must already be the chosen one, not a
// zero-initialised Scalar that a later dynamic initialiser overwrites.
const Isa g_isa_at_static_init = active_isa();

TEST(Isa, ChosenAtTheFirstLookupEvenDuringStaticInitialisation) {
  EXPECT_EQ(g_isa_at_static_init, best_isa()) << isa_name(g_isa_at_static_init);
}

TEST(Arena, MeasuringCountsAlignedBlocks) {
  Arena measure;
  EXPECT_TRUE(measure.measuring());
  EXPECT_EQ(measure.allocate<float>(3), nullptr);
  EXPECT_EQ(measure.allocate<std::uint8_t>(65), nullptr);
  EXPECT_EQ(measure.used(), 64u + 128u);
}

TEST(Arena, RealArenaAlignsAndStopsWhenFull) {
  std::vector<std::uint8_t> buffer(Arena::with_alignment_slack(256));
  Arena arena(buffer.data() + 1, buffer.size() - 1);  // deliberately misaligned buffer
  float* a = arena.allocate<float>(10);
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a) % Arena::kAlign, 0u);
  std::uint8_t* b = arena.allocate<std::uint8_t>(100);
  ASSERT_NE(b, nullptr);
  EXPECT_GE(b, reinterpret_cast<std::uint8_t*>(a + 10));
  EXPECT_NE(arena.allocate<std::uint8_t>(64), nullptr);  // exactly fills the 256 bytes
  EXPECT_EQ(arena.allocate<std::uint8_t>(64 * 3), nullptr);
  EXPECT_TRUE(arena.exhausted());
  EXPECT_LE(arena.used(), arena.capacity());
}

TEST(Arena, OverflowingSizesSaturateInsteadOfWrapping) {
  // count * sizeof(T) wraps to 0: a real arena must not hand out a block for it.
  std::vector<std::uint8_t> buffer(Arena::with_alignment_slack(256));
  Arena arena(buffer.data(), buffer.size());
  EXPECT_EQ(arena.allocate<float>(SIZE_MAX / sizeof(float) + 1), nullptr);
  EXPECT_TRUE(arena.exhausted());
  Arena real_round(buffer.data(), buffer.size());
  EXPECT_EQ(real_round.allocate_bytes(SIZE_MAX - 10), nullptr);  // rounding up wraps
  EXPECT_TRUE(real_round.exhausted());
  // A measuring arena reports an impossible size, and keeps reporting it.
  Arena wrap_count;
  wrap_count.allocate<float>(SIZE_MAX / sizeof(float) + 1);
  EXPECT_EQ(wrap_count.used(), Arena::kImpossible);
  wrap_count.allocate<float>(1);
  EXPECT_EQ(wrap_count.used(), Arena::kImpossible);
  Arena wrap_round;
  wrap_round.allocate_bytes(SIZE_MAX - 10);
  EXPECT_EQ(wrap_round.used(), Arena::kImpossible);
  Arena wrap_sum;
  wrap_sum.allocate_bytes(SIZE_MAX / 2 + 1);
  wrap_sum.allocate_bytes(SIZE_MAX / 2 + 1);
  EXPECT_EQ(wrap_sum.used(), Arena::kImpossible);
  EXPECT_EQ(Arena::with_alignment_slack(SIZE_MAX - 10), Arena::kImpossible);
  EXPECT_EQ(Arena::with_alignment_slack(Arena::kImpossible), Arena::kImpossible);
}

TEST(Arena, NullBufferIsExhaustedNotMeasuring) {
  Arena arena(nullptr, 1024);
  EXPECT_EQ(arena.allocate<float>(1), nullptr);
  EXPECT_TRUE(arena.exhausted());
}

TEST(Clock, IsMonotonic) {
  const auto a = monotonic_ns();
  const auto b = monotonic_ns();
  EXPECT_GE(b, a);
}

TEST(MappedFile, MapsAFileAndReportsErrors) {
  MappedFile f;
  ASSERT_TRUE(f.open(test::data_path("golden/detections_640x480.txt").c_str())) << f.error();
  EXPECT_GT(f.size(), 0u);
  EXPECT_EQ(f.data()[0], '5');  // the file starts with the first box's x, 577.77...
  MappedFile missing;
  EXPECT_FALSE(missing.open("/nonexistent/ubd.ubm"));
  EXPECT_NE(missing.error().find("cannot open"), std::string::npos);
}

TEST(Isa, ScalarAlwaysAvailableAndForcible) {
  const Isa before = active_isa();
  EXPECT_TRUE(isa_available(Isa::Scalar));
  EXPECT_TRUE(force_isa(Isa::Scalar));
  EXPECT_EQ(active_isa(), Isa::Scalar);
  EXPECT_TRUE(force_isa(before));
  Isa parsed;
  EXPECT_TRUE(parse_isa("scalar", &parsed));
  EXPECT_EQ(parsed, Isa::Scalar);
  EXPECT_FALSE(parse_isa("mmx", &parsed));
  for (Isa isa : kAllIsas) {
    EXPECT_TRUE(parse_isa(isa_name(isa), &parsed)) << isa_name(isa);
    EXPECT_EQ(parsed, isa);
  }
  // The AVX-512 table takes its other kernels from AVX2: it may only exist with AVX2.
  if (cpu_features().avx512) {
    EXPECT_TRUE(cpu_features().avx2);
  }
  if (isa_available(Isa::Avx512)) {
    EXPECT_TRUE(isa_available(Isa::Avx2));
    EXPECT_EQ(best_isa(), Isa::Avx512);
  }
#if defined(__ARM_NEON)
  // Compiled for NEON (aarch64, or armv7 with -mfpu=neon): the CPU (or qemu) must report it,
  // or the NEON kernels would silently never be tested.
  EXPECT_TRUE(cpu_features().neon);
  EXPECT_TRUE(isa_available(Isa::Neon));
#endif
}

}  // namespace
}  // namespace ubd
