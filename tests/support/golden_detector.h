// The golden-image detector tests' common set-up: the imported AcfInria model (shipped
// acfinria.ubm) opened in one arithmetic, a detector sized for the largest golden image, the
// golden cases and their toolbox reference detections (tests/golden/README.md).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "engine/detect/detector.h"
#include "simd/isa.h"
#include "tests/support/test_data.h"

namespace ubd::test {

struct GoldenCase {
  const char* image;      // under tests/golden/
  const char* reference;  // txt under tests/golden/, or a Penn-Fudan image name in the CSV
  bool nms;
};

inline constexpr GoldenCase kGoldenCases[] = {
    {"crop001501.ppm", "detections_crop001501.txt", true},
    {"crop001501.ppm", "detections_crop001501_noNms.txt", false},
    {"test640x480.ppm", "detections_640x480.txt", true},
    {"pennfudan_dev/FudanPed00009.ppm", "FudanPed00009.png", true},
    {"pennfudan_dev/FudanPed00015.ppm", "FudanPed00015.png", true},
};

// Reads a case's image; false when it is missing or unreadable.
bool read_golden_image(const GoldenCase& c, RgbImage* out);

class GoldenDetectorTest : public ::testing::Test {
 protected:
  explicit GoldenDetectorTest(Arithmetic arithmetic) : arithmetic_(arithmetic) {}
  void SetUp() override;
  void TearDown() override;  // back to the best ISA

  // The toolbox's detections for a case.
  std::vector<Detection> reference(const GoldenCase& c);
  std::vector<Detection> detect(const RgbImage& img, bool nms);
  // Every vector ISA this binary and CPU have gives, on every golden case, the scalar
  // detections bit for bit; `also` (when given) then checks that ISA's detections further.
  using IsaCheck = std::function<void(Isa, const GoldenCase&, const std::vector<Detection>&)>;
  void expect_every_isa_gives_the_scalar_detections(const IsaCheck& also = {});

  static constexpr int kMaxW = 1060, kMaxH = 605;  // the largest golden image
  Arithmetic arithmetic_;
  std::vector<std::uint8_t> blob_;
  std::vector<std::uint64_t> aligned_;  // the blob, 8-byte aligned as the model requires
  DetectorModel model_;
  std::vector<std::uint8_t> arena_;
  Detector detector_;
  std::map<std::string, std::vector<Detection>> csv_;  // Penn-Fudan reference detections by image
};

}  // namespace ubd::test
