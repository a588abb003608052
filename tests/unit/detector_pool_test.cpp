// A caller-supplied worker pool (engine/core/worker_pool.h): detect() with 1-4 workers gives
// exactly the detections of a detector without a pool, in the same order, for AcfInria and the
// default bundle on the repository's real frames (and on sizes that are not multiples of the
// shrink, which stream their first octave); the pyramid's levels are bit-identical; detect()
// allocates nothing with the pool. The `tsan` preset runs this under ThreadSanitizer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "engine/cli/worker_threads.h"
#include "engine/detect/detector.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

struct Loaded {
  std::vector<std::uint8_t> blob;
  DetectorModel model;
};

void load(const std::string& name, Loaded* out) {
  out->blob = test::read_bytes(test::data_path("../models/shipped/" + name));
  ASSERT_FALSE(out->blob.empty()) << name;
  ASSERT_EQ(out->model.open(out->blob.data(), out->blob.size()), Status::kOk) << out->model.error();
}

// A valid pool that runs every task on the calling thread, last index first: results must not
// depend on the order in which lanes take their work.
void reversed_serial_pool(void*, int count, WorkerTask task, void* context) {
  for (int i = count - 1; i >= 0; --i) task(context, i);
}

struct Frames {
  std::vector<test::RgbImage> images;
  std::vector<ImageView> views;
};

void load_frames(Frames* out) {
  for (const char* name : {"golden/test640x480.ppm", "golden/pennfudan_FudanPed00047.ppm", "golden/crop001501.ppm"}) {
    test::RgbImage img;
    ASSERT_TRUE(test::read_ppm(test::data_path(name), &img)) << name;
    out->images.push_back(std::move(img));
  }
  for (const test::RgbImage& img : out->images) out->views.push_back(img.view());
  // Not multiples of the shrink (the first exact level is then resampled, streamed).
  ImageView odd = out->images[0].view();
  odd.width = 637;
  odd.height = 473;
  out->views.push_back(odd);
}

// The largest repository frame (crop001501.ppm).
constexpr int kMaxW = 1060, kMaxH = 605;

class PooledDetector {
 public:
  bool init(const DetectorModel& model, int workers) {
    DetectorLimits limits;
    limits.max_workers = workers;
    arena_.resize(Detector::arena_bytes(model, kMaxW, kMaxH, limits));
    return !arena_.empty() && detector_.init(model, kMaxW, kMaxH, arena_.data(), arena_.size(), limits) == Status::kOk;
  }
  Detector& detector() { return detector_; }

 private:
  std::vector<std::uint8_t> arena_;
  Detector detector_;
};

std::vector<Detection> detect(Detector& d, const ImageView& frame) {
  Detections found;
  EXPECT_EQ(d.detect(frame, &found), Status::kOk);
  return std::vector<Detection>(found.items, found.items + found.count);
}

// Field by field, bit for bit (scores and boxes as bits: identical arithmetic, not close).
bool identical(const std::vector<Detection>& a, const std::vector<Detection>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(&a[i].box, &b[i].box, sizeof(Box)) != 0 || std::memcmp(&a[i].source, &b[i].source, sizeof(Box)) ||
        std::memcmp(&a[i].score, &b[i].score, sizeof(float)) != 0 || a[i].member != b[i].member)
      return false;
  return true;
}

bool same_pyramid(const Pyramid& a, const Pyramid& b) {
  if (a.level_count() != b.level_count()) return false;
  for (int i = 0; i < a.level_count(); ++i) {
    const ConstChannelPlanes& x = a.level(i).channels;
    const ConstChannelPlanes& y = b.level(i).channels;
    if (x.width != y.width || x.height != y.height || x.channels != y.channels) return false;
    if (std::memcmp(x.data, y.data, sizeof(float) * x.channel_stride * x.channels) != 0) return false;
  }
  return true;
}

void expect_pool_matches_one_thread(const char* model_name) {
  Loaded loaded;
  ASSERT_NO_FATAL_FAILURE(load(model_name, &loaded));
  Frames frames;
  ASSERT_NO_FATAL_FAILURE(load_frames(&frames));
  PooledDetector reference;
  ASSERT_TRUE(reference.init(loaded.model, 1));
  std::vector<std::vector<Detection>> expected;
  for (const ImageView& v : frames.views) expected.push_back(detect(reference.detector(), v));
  ASSERT_GT(expected[0].size(), 0u) << "the test frame must give detections to compare";

  for (int workers = 1; workers <= 4; ++workers) {
    WorkerThreads threads(workers);
    PooledDetector pooled;
    ASSERT_TRUE(pooled.init(loaded.model, workers));
    pooled.detector().set_worker_pool(threads.pool());
    // Twice over the frames: the second pass reuses the plans and borders of the first.
    for (int pass = 0; pass < 2; ++pass)
      for (std::size_t f = 0; f < frames.views.size(); ++f) {
        EXPECT_TRUE(identical(detect(pooled.detector(), frames.views[f]), expected[f]))
            << model_name << ", " << workers << " workers, frame " << f << ", pass " << pass;
        // The reference's pyramid of that frame, against the pooled one.
        detect(reference.detector(), frames.views[f]);
        EXPECT_TRUE(same_pyramid(pooled.detector().pyramid(), reference.detector().pyramid()))
            << model_name << ", " << workers << " workers, frame " << f;
      }
    // The same detector, its tasks run on one thread in reverse order.
    pooled.detector().set_worker_pool(WorkerPool{&reversed_serial_pool, nullptr});
    for (std::size_t f = 0; f < frames.views.size(); ++f)
      EXPECT_TRUE(identical(detect(pooled.detector(), frames.views[f]), expected[f]))
          << model_name << ", " << workers << " lanes in reverse, frame " << f;
  }
}

TEST(DetectorPool, AcfInriaWithOneToFourWorkersMatchesNoPool) { expect_pool_matches_one_thread("acfinria.ubm"); }

TEST(DetectorPool, DefaultBundleWithOneToFourWorkersMatchesNoPool) {
  expect_pool_matches_one_thread("ubd_default.ubm");
}

TEST(DetectorPool, DetectAndRescanAllocateNothingWithThePool) {
  Loaded loaded;
  ASSERT_NO_FATAL_FAILURE(load("ubd_default.ubm", &loaded));
  Frames frames;
  ASSERT_NO_FATAL_FAILURE(load_frames(&frames));
  WorkerThreads threads(2);
  PooledDetector pooled;
  ASSERT_TRUE(pooled.init(loaded.model, 2));
  pooled.detector().set_worker_pool(threads.pool());
  Detections found;
  test::AllocationScope scope;
  for (const ImageView& v : frames.views) {
    ASSERT_EQ(pooled.detector().detect(v, &found), Status::kOk);
    ASSERT_EQ(pooled.detector().rescan(&found), Status::kOk);
  }
  EXPECT_EQ(scope.allocations(), 0u);
}

// A serial pool that records how detect() calls it.
struct CallLog {
  int calls = 0;
  int most_tasks = 0;
};
void logging_pool(void* context, int count, WorkerTask task, void* task_context) {
  CallLog& log = *static_cast<CallLog*>(context);
  ++log.calls;
  log.most_tasks = std::max(log.most_tasks, count);
  for (int i = 0; i < count; ++i) task(task_context, i);
}

TEST(DetectorPool, DetectHandsThePyramidAndTheScansToThePoolWithinTheWorkerLimit) {
  for (const char* name : {"acfinria.ubm", "ubd_default.ubm"}) {
    Loaded loaded;
    ASSERT_NO_FATAL_FAILURE(load(name, &loaded));
    Frames frames;
    ASSERT_NO_FATAL_FAILURE(load_frames(&frames));
    for (int workers : {2, 3}) {
      PooledDetector pooled;
      ASSERT_TRUE(pooled.init(loaded.model, workers));
      CallLog log;
      pooled.detector().set_worker_pool(WorkerPool{&logging_pool, &log});
      detect(pooled.detector(), frames.views[0]);
      // Three pyramid rounds (conversion, octaves, first octave's levels) and one of scans.
      EXPECT_EQ(log.calls, 4) << name << ", " << workers << " workers";
      EXPECT_EQ(log.most_tasks, workers) << name;
      // Without the hook nothing is handed out.
      pooled.detector().set_worker_pool(WorkerPool());
      detect(pooled.detector(), frames.views[0]);
      EXPECT_EQ(log.calls, 4) << name;
    }
  }
}

TEST(DetectorPool, WorkerLimitsOutsideTheRangeAreRefused) {
  Loaded loaded;
  ASSERT_NO_FATAL_FAILURE(load("acfinria.ubm", &loaded));
  for (int workers : {0, -1, DetectorLimits::kMaxWorkers + 1}) {
    DetectorLimits limits;
    limits.max_workers = workers;
    EXPECT_EQ(Detector::arena_bytes(loaded.model, 640, 480, limits), 0u) << workers;
    std::vector<std::uint8_t> buffer(1 << 20);
    Arena arena(buffer.data(), buffer.size());
    Detector d;
    EXPECT_EQ(d.init(loaded.model, 640, 480, arena, limits), Status::kBadConfig) << workers;
  }
}

TEST(DetectorPool, TooManyCandidatesIsReportedAsOnOneThread) {
  Loaded loaded;
  ASSERT_NO_FATAL_FAILURE(load("acfinria.ubm", &loaded));
  Frames frames;
  ASSERT_NO_FATAL_FAILURE(load_frames(&frames));
  // The frame's candidate count with room to spare, then limits just at it and one below.
  PooledDetector counting;
  ASSERT_TRUE(counting.init(loaded.model, 1));
  Detections all;
  DetectOptions raw;
  raw.nms = false;
  ASSERT_EQ(counting.detector().detect(frames.views[0], &all, raw), Status::kOk);
  ASSERT_GT(all.count, 1);
  WorkerThreads threads(2);
  for (int limit : {all.count, all.count - 1}) {
    DetectorLimits limits;
    limits.max_candidates = limit;
    limits.max_workers = 2;
    std::vector<std::uint8_t> arena(Detector::arena_bytes(loaded.model, 640, 480, limits));
    Detector d;
    ASSERT_EQ(d.init(loaded.model, 640, 480, arena.data(), arena.size(), limits), Status::kOk);
    d.set_worker_pool(threads.pool());
    Detections found;
    EXPECT_EQ(d.detect(frames.views[0], &found, raw), limit == all.count ? Status::kOk : Status::kOutputTooSmall)
        << limit;
  }
}

}  // namespace
}  // namespace ubd
