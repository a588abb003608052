// Golden equivalence with the toolbox: the imported AcfInria model's detections on the golden
// images match acfDetect's (tests/golden/README.md), with and without NMS, on every ISA, and
// every ISA returns exactly the scalar detections. Measured numbers are printed per image.
// All in the reference arithmetic (simd/arithmetic.h); the default, portable one:
// detector_portable_test.cpp.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "engine/detect/detector.h"
#include "simd/isa.h"
#include "tests/support/detector_golden_match.h"
#include "tests/support/golden_detector.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

using test::GoldenCase;
using test::kGoldenCases;

class DetectorGolden : public test::GoldenDetectorTest {
 protected:
  DetectorGolden() : GoldenDetectorTest(Arithmetic::kReference) {}
};

TEST_F(DetectorGolden, MatchesTheToolboxOnEveryImage) {
  ASSERT_TRUE(force_isa(Isa::Scalar));
  for (const GoldenCase& c : kGoldenCases) {
    test::RgbImage img;
    ASSERT_TRUE(test::read_golden_image(c, &img)) << c.image;
    const std::vector<Detection> ref = reference(c);
    ASSERT_FALSE(ref.empty()) << c.reference;
    const test::GoldenMatch m = test::match_golden(ref, detect(img, c.nms));
    std::printf("[golden] %-34s %-6s %s\n", c.image, c.nms ? "nms" : "no-nms", test::describe(m).c_str());
    EXPECT_TRUE(m.ok()) << c.image << " vs " << c.reference << ": " << test::describe(m);
  }
}

TEST_F(DetectorGolden, EveryIsaGivesTheScalarDetections) {
  // Also against the toolbox on each ISA (channels may differ per ISA even if the cascade does not).
  expect_every_isa_gives_the_scalar_detections([&](Isa isa, const GoldenCase& c, const std::vector<Detection>& got) {
    const test::GoldenMatch m = test::match_golden(reference(c), got);
    EXPECT_TRUE(m.ok()) << isa_name(isa) << " " << c.image << ": " << test::describe(m);
  });
}

TEST_F(DetectorGolden, FramesOfOtherSizesInBetweenChangeNothing) {
  // The detector keeps compiled feature offsets per pyramid level; frames of other sizes
  // (other level strides) in between must not leave stale offsets behind. Reference: a new
  // detector for each image; then one detector over all the images, twice.
  std::vector<std::vector<Detection>> fresh;
  for (const GoldenCase& c : kGoldenCases) {
    test::RgbImage img;
    ASSERT_TRUE(test::read_golden_image(c, &img));
    Detector own;
    std::vector<std::uint8_t> arena(arena_.size());
    ASSERT_EQ(own.init(model_, kMaxW, kMaxH, arena.data(), arena.size()), Status::kOk);
    Detections found;
    ASSERT_EQ(own.detect(img.view(), &found, DetectOptions{false}), Status::kOk);
    ASSERT_GT(found.count, 0) << c.image;
    fresh.emplace_back(found.items, found.items + found.count);
  }
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      test::RgbImage img;
      ASSERT_TRUE(test::read_golden_image(kGoldenCases[i], &img));
      const std::vector<Detection> got = detect(img, false);
      ASSERT_EQ(got.size(), fresh[i].size()) << kGoldenCases[i].image << " pass " << pass;
      EXPECT_EQ(std::memcmp(got.data(), fresh[i].data(), sizeof(Detection) * got.size()), 0)
          << kGoldenCases[i].image << " pass " << pass;
    }
  }
}

TEST_F(DetectorGolden, EveryIsaCascadeKeepsTheScalarWindowsOnOnePyramid) {
  // The cascade kernels alone on identical channels: one scalar pyramid per image, rescanned
  // without NMS (every window that passes, with its score) by each ISA's kernel.
  for (const GoldenCase& c : kGoldenCases) {
    test::RgbImage img;
    ASSERT_TRUE(test::read_golden_image(c, &img));
    ASSERT_TRUE(force_isa(Isa::Scalar));
    const std::vector<Detection> scalar = detect(img, false);
    ASSERT_FALSE(scalar.empty()) << c.image;
    for (Isa isa : kVectorIsas) {
      if (!force_isa(isa)) continue;
      Detections found;
      ASSERT_EQ(detector_.rescan(&found, DetectOptions{false}), Status::kOk);
      ASSERT_EQ(found.count, static_cast<int>(scalar.size())) << isa_name(isa) << " " << c.image;
      EXPECT_EQ(std::memcmp(found.items, scalar.data(), sizeof(Detection) * scalar.size()), 0)
          << isa_name(isa) << " " << c.image;
    }
  }
}

}  // namespace
}  // namespace ubd
