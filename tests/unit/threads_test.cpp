// Threads sharing one model: two threads, each with its own Detector (and arena) and its own
// PoseClassifier, over one DetectorModel (the shipped default bundle) and one PoseModel, give
// exactly the single-thread results frame after frame. The `tsan` preset runs this under
// ThreadSanitizer, which reports any data race on the shared models or blobs.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <thread>
#include <vector>

#include "engine/detect/detector.h"
#include "engine/pose/pose_classifier.h"
#include "tests/support/shipped_models.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

struct Result {
  std::vector<Box> boxes;
  std::vector<float> scores;
  std::vector<int> poses;
};

bool same(const Result& a, const Result& b) {
  return a.boxes.size() == b.boxes.size() && a.scores == b.scores && a.poses == b.poses &&
         std::equal(a.boxes.begin(), a.boxes.end(), b.boxes.begin(),
                    [](const Box& x, const Box& y) { return std::memcmp(&x, &y, sizeof x) == 0; });
}

// One worker: its own detector and classifier over the shared models.
class Worker {
 public:
  bool init(const DetectorModel& det, const PoseModel& pose, int w, int h) {
    det_arena_.resize(Detector::arena_bytes(det, w, h));
    pose_arena_.resize(PoseClassifier::arena_bytes(pose));
    Arena arena(pose_arena_.data(), pose_arena_.size());
    return detector_.init(det, w, h, det_arena_.data(), det_arena_.size()) == Status::kOk &&
           classifier_.init(pose, arena) == Status::kOk;
  }
  bool run(const ImageView& frame, Result* out) {
    Detections found;
    if (detector_.detect(frame, &found) != Status::kOk) return false;
    out->boxes.clear(), out->scores.clear(), out->poses.clear();
    for (int i = 0; i < found.count; ++i) {
      PoseResult r;
      if (classifier_.classify(frame, found.items[i].box, &r) != Status::kOk) return false;
      out->boxes.push_back(found.items[i].box);
      out->scores.push_back(found.items[i].score);
      out->poses.push_back(static_cast<int>(r.label));
    }
    return true;
  }

 private:
  std::vector<std::uint8_t> det_arena_, pose_arena_;
  Detector detector_;
  PoseClassifier classifier_;
};

TEST(Threads, TwoThreadsSharingOneModelGiveTheSingleThreadResults) {
  test::ShippedModels models;
  ASSERT_TRUE(test::open_shipped_models(&models));
  const DetectorModel& det_model = models.detector;
  const PoseModel& pose_model = models.pose;

  test::RgbImage a, b;
  ASSERT_TRUE(test::read_ppm(test::data_path("golden/test640x480.ppm"), &a));
  ASSERT_TRUE(test::read_ppm(test::data_path("golden/crop001501.ppm"), &b));
  ImageView views[2] = {a.view(), b.view()};
  for (ImageView& v : views) v.width = std::min(v.width, 320), v.height = std::min(v.height, 240);

  // Single-thread reference.
  Worker reference;
  ASSERT_TRUE(reference.init(det_model, pose_model, 320, 240));
  Result want[2];
  for (int v = 0; v < 2; ++v) ASSERT_TRUE(reference.run(views[v], &want[v]));
  EXPECT_GT(want[0].boxes.size() + want[1].boxes.size(), 0u);

  constexpr int kThreads = 2, kFrames = 40;
  std::atomic<int> mismatches{0}, failures{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      Worker w;
      if (!w.init(det_model, pose_model, 320, 240)) {
        ++failures;
        return;
      }
      Result got;
      for (int f = 0; f < kFrames; ++f) {
        const int v = (f + t) % 2;  // the two threads on different frames at the same time
        if (!w.run(views[v], &got)) {
          ++failures;
          continue;
        }
        if (!same(got, want[v])) ++mismatches;
      }
    });
  }
  for (std::thread& th : threads) th.join();
  EXPECT_EQ(failures.load(), 0);
  EXPECT_EQ(mismatches.load(), 0);
}

}  // namespace
}  // namespace ubd
