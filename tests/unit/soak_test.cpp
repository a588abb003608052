// Soak: thousands of frames through one Detector (the shipped default bundle) and one
// PoseClassifier (the shipped pose model), cycling three real frames. Every pass must
// give the first pass's results bit for bit, the loop must not touch the heap, and the
// process's resident memory must stay flat. UBD_SOAK_FRAMES sets the count (default 10000;
// the sanitizer presets run fewer, see tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "engine/detect/detector.h"
#include "engine/pose/pose_classifier.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/shipped_models.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

// Resident set size in KB from /proc/self/statm (0 where it cannot be read).
long resident_kb() {
  FILE* f = std::fopen("/proc/self/statm", "r");
  if (f == nullptr) return 0;
  long pages = 0, resident = 0;
  const int n = std::fscanf(f, "%ld %ld", &pages, &resident);
  std::fclose(f);
  return n == 2 ? resident * 4 : 0;
}

struct FrameResult {
  std::vector<Detection> boxes;
  std::vector<PoseResult> poses;
};

bool same(const FrameResult& a, const FrameResult& b) {
  if (a.boxes.size() != b.boxes.size()) return false;
  for (std::size_t i = 0; i < a.boxes.size(); ++i) {
    if (std::memcmp(&a.boxes[i].box, &b.boxes[i].box, sizeof(Box)) != 0 || a.boxes[i].score != b.boxes[i].score)
      return false;
    if (a.poses[i].label != b.poses[i].label ||
        std::memcmp(a.poses[i].scores, b.poses[i].scores, sizeof a.poses[i].scores) != 0)
      return false;
  }
  return true;
}

TEST(Soak, ThousandsOfFramesSameResultsNoHeapFlatMemory) {
  const char* env = std::getenv("UBD_SOAK_FRAMES");
  const int frames = env ? std::atoi(env) : 10000;
  ASSERT_GT(frames, 0);
  test::ShippedModels models;
  ASSERT_TRUE(test::open_shipped_models(&models));
  const DetectorModel& det_model = models.detector;
  const PoseModel& pose_model = models.pose;

  test::RgbImage full, crop, small;
  ASSERT_TRUE(test::read_ppm(test::data_path("golden/test640x480.ppm"), &full));
  ASSERT_TRUE(test::read_ppm(test::data_path("golden/crop001501.ppm"), &crop));
  ASSERT_TRUE(test::read_ppm(test::data_path("golden/pennfudan_dev/FudanPed00009.ppm"), &small));
  // Three real frames cut to at most 320x240 (the pixel rows keep their stride): well under a
  // minute for 10,000 frames on one core.
  ImageView views[3] = {full.view(), crop.view(), small.view()};
  for (ImageView& v : views) v.width = std::min(v.width, 320), v.height = std::min(v.height, 240);
  int max_w = 0, max_h = 0;
  for (const ImageView& v : views) max_w = std::max(max_w, v.width), max_h = std::max(max_h, v.height);

  std::vector<std::uint8_t> det_arena(Detector::arena_bytes(det_model, max_w, max_h));
  Detector detector;
  ASSERT_EQ(detector.init(det_model, max_w, max_h, det_arena.data(), det_arena.size()), Status::kOk);
  std::vector<std::uint8_t> pose_arena(PoseClassifier::arena_bytes(pose_model));
  Arena arena(pose_arena.data(), pose_arena.size());
  PoseClassifier pose;
  ASSERT_EQ(pose.init(pose_model, arena), Status::kOk);

  // The first pass, kept as the reference; the caller-side vectors are sized here, outside
  // the counted loop.
  constexpr int kMaxBoxes = 64;
  FrameResult first[3], now;
  now.boxes.resize(kMaxBoxes);
  now.poses.resize(kMaxBoxes);
  for (int v = 0; v < 3; ++v) {
    Detections found;
    ASSERT_EQ(detector.detect(views[v], &found), Status::kOk);
    ASSERT_LE(found.count, kMaxBoxes);
    for (int i = 0; i < found.count; ++i) {
      PoseResult r;
      ASSERT_EQ(pose.classify(views[v], found.items[i].box, &r), Status::kOk);
      first[v].boxes.push_back(found.items[i]);
      first[v].poses.push_back(r);
    }
  }
  EXPECT_GT(first[0].boxes.size() + first[1].boxes.size() + first[2].boxes.size(), 0u);

  const long rss_before = resident_kb();
  int mismatches = 0;
  std::size_t allocations = 0;
  {
    test::AllocationScope scope;
    for (int f = 0; f < frames; ++f) {
      const int v = f % 3;
      Detections found;
      if (detector.detect(views[v], &found) != Status::kOk || found.count > kMaxBoxes) {
        ++mismatches;
        continue;
      }
      now.boxes.resize(static_cast<std::size_t>(found.count));  // shrinking or regrowing within capacity
      now.poses.resize(static_cast<std::size_t>(found.count));
      for (int i = 0; i < found.count; ++i) {
        now.boxes[static_cast<std::size_t>(i)] = found.items[i];
        pose.classify(views[v], found.items[i].box, &now.poses[static_cast<std::size_t>(i)]);
      }
      if (!same(now, first[v])) ++mismatches;
    }
    allocations = scope.allocations();
  }
  const long rss_after = resident_kb();
  std::printf("soak: %d frames, %d mismatches, %zu allocations, RSS %ld -> %ld KB\n", frames, mismatches, allocations,
              rss_before, rss_after);
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(allocations, 0u);
  // Flat: within 1 MB (page-cache noise), far below one arena's size.
  EXPECT_LE(rss_after - rss_before, 1024) << "resident memory grew";
}

}  // namespace
}  // namespace ubd
