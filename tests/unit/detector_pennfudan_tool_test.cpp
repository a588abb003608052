// Golden equivalence on every Penn-Fudan dev image that the toolbox's acfDetect produced
// detections for (tests/golden/pennfudan_dev/acfinria_detections.csv), decoding the PNGs of
// ../shared/data/pennfudan/PNGImages with OpenCV. Skips when the shared data is absent.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "engine/detect/detector.h"
#include "simd/isa.h"
#include "tests/support/test_data.h"
#include "tests/unit/detector_golden_match.h"

namespace ubd {
namespace {

TEST(DetectorPennFudan, EveryDevImageMatchesTheToolbox) {
  const std::string dir = test::shared_path("data/pennfudan/PNGImages");
  if (dir.empty()) GTEST_SKIP() << "../shared/data/pennfudan absent";
  const auto reference = test::read_reference_csv(test::data_path("golden/pennfudan_dev/acfinria_detections.csv"));
  ASSERT_GT(reference.size(), 50u);

  const std::vector<std::uint8_t> blob = test::read_bytes(test::data_path("../models/shipped/acfinria.ubm"));
  std::vector<std::uint64_t> aligned(blob.size() / 8 + 1);
  std::memcpy(aligned.data(), blob.data(), blob.size());
  DetectorModel model;
  ASSERT_EQ(model.open(aligned.data(), blob.size()), Status::kOk) << model.error();
  constexpr int kMaxW = 1024, kMaxH = 1024;
  std::vector<std::uint8_t> arena(Detector::arena_bytes(model, kMaxW, kMaxH));
  Detector detector;
  ASSERT_EQ(detector.init(model, kMaxW, kMaxH, arena.data(), arena.size()), Status::kOk);

  int images = 0, matched = 0, refs = 0, found = 0;
  double worst_iou = 1, worst_rel = 0;
  for (const auto& [name, ref] : reference) {
    const cv::Mat bgr = cv::imread(dir + "/" + name, cv::IMREAD_COLOR);
    ASSERT_FALSE(bgr.empty()) << name;
    const ImageView view{bgr.data, bgr.cols, bgr.rows, static_cast<std::ptrdiff_t>(bgr.step[0]), PixelFormat::kBgr8};
    Detections got;
    ASSERT_EQ(detector.detect(view, &got), Status::kOk) << name;
    const test::GoldenMatch m = test::match_golden(ref, std::vector<Detection>(got.items, got.items + got.count));
    ++images;
    matched += m.ok();
    refs += m.references;
    found += m.found;
    if (m.found) {
      worst_iou = std::min(worst_iou, m.worst_iou);
      worst_rel = std::max(worst_rel, m.worst_score_rel);
    }
    std::printf("[golden] %s %dx%d: %s\n", name.c_str(), bgr.cols, bgr.rows, test::describe(m).c_str());
    EXPECT_TRUE(m.ok()) << name << " (" << bgr.cols << "x" << bgr.rows << "): " << test::describe(m);
  }
  std::printf("[golden] Penn-Fudan dev: %d/%d images match, %d/%d reference boxes found; worst IoU %.6f, worst "
              "score error %.4f%% (matched boxes)\n",
              matched, images, found, refs, worst_iou, worst_rel * 100);
}

}  // namespace
}  // namespace ubd
