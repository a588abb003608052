#include "tests/support/golden_detector.h"

#include <cstring>

#include "simd/isa.h"
#include "tests/support/detector_golden_match.h"

namespace ubd::test {

bool read_golden_image(const GoldenCase& c, RgbImage* out) {
  return read_ppm(data_path(std::string("golden/") + c.image), out);
}

void GoldenDetectorTest::SetUp() {
  blob_ = read_bytes(data_path("../models/shipped/acfinria.ubm"));
  ASSERT_FALSE(blob_.empty());
  aligned_.resize(blob_.size() / 8 + 1);
  std::memcpy(aligned_.data(), blob_.data(), blob_.size());
  ASSERT_EQ(model_.open(aligned_.data(), blob_.size()), Status::kOk) << model_.error();
  model_.set_arithmetic(arithmetic_);
  arena_.resize(Detector::arena_bytes(model_, kMaxW, kMaxH));
  ASSERT_GT(arena_.size(), 0u);
  ASSERT_EQ(detector_.init(model_, kMaxW, kMaxH, arena_.data(), arena_.size()), Status::kOk);
  csv_ = read_reference_csv(data_path("golden/pennfudan_dev/acfinria_detections.csv"));
}

void GoldenDetectorTest::TearDown() { force_isa(best_isa()); }

std::vector<Detection> GoldenDetectorTest::reference(const GoldenCase& c) {
  const std::string ref = c.reference;
  if (ref.size() > 4 && ref.compare(ref.size() - 4, 4, ".png") == 0) return csv_[ref];
  return read_reference_txt(data_path("golden/" + ref));
}

std::vector<Detection> GoldenDetectorTest::detect(const RgbImage& img, bool nms) {
  Detections found;
  DetectOptions o;
  o.nms = nms;
  EXPECT_EQ(detector_.detect(img.view(), &found, o), Status::kOk);
  return std::vector<Detection>(found.items, found.items + found.count);
}

void GoldenDetectorTest::expect_every_isa_gives_the_scalar_detections(const IsaCheck& also) {
  for (const GoldenCase& c : kGoldenCases) {
    RgbImage img;
    ASSERT_TRUE(read_golden_image(c, &img));
    ASSERT_TRUE(force_isa(Isa::Scalar));
    const std::vector<Detection> scalar = detect(img, c.nms);
    for (Isa isa : kVectorIsas) {
      if (!force_isa(isa)) continue;
      const std::vector<Detection> got = detect(img, c.nms);
      ASSERT_EQ(got.size(), scalar.size()) << isa_name(isa) << " " << c.image;
      for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(std::memcmp(&got[i], &scalar[i], sizeof(Detection)), 0)
            << isa_name(isa) << " " << c.image << " detection " << i << ": score " << got[i].score << " vs "
            << scalar[i].score;
      }
      if (also) also(isa, c, got);
    }
  }
}

}  // namespace ubd::test
