// The Detector API contract: arena size known up front and sufficient, zero heap allocation
// in detect() for any frame up to the maximum (counted), clear status codes for bad input,
// caller-provided output, and the general-depth path agreeing with the depth-2 path.
#include <gtest/gtest.h>

#include <cstring>
#include <type_traits>
#include <utility>
#include <vector>

#include "engine/blob/crc32.h"
#include "engine/channels/channels.h"
#include "engine/channels/pyramid.h"
#include "engine/detect/detector.h"
#include "engine/pose/pose_classifier.h"
#include "engine/pose/pose_features.h"
#include "simd/isa.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

// A copy would share the original's arena blocks: the engine objects that own arena memory
// cannot be copied (one per thread is built and init()ed, never copied).
template <typename T>
constexpr bool kNotCopyable = !std::is_copy_constructible_v<T> && !std::is_copy_assignable_v<T>;
static_assert(kNotCopyable<Detector>);
static_assert(kNotCopyable<Pyramid>);
static_assert(kNotCopyable<ChannelComputer>);
static_assert(kNotCopyable<PoseFeatureExtractor>);
static_assert(kNotCopyable<PoseClassifier>);
static_assert(std::is_default_constructible_v<Detector> && std::is_default_constructible_v<PoseClassifier>);

class DetectorApi : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::vector<std::uint8_t> bytes = test::read_bytes(test::data_path("../models/shipped/acfinria.ubm"));
    ASSERT_FALSE(bytes.empty());
    size_ = bytes.size();
    blob_.resize(size_ / 8 + 1);
    std::memcpy(blob_.data(), bytes.data(), size_);
    ASSERT_EQ(model_.open(blob_.data(), size_), Status::kOk) << model_.error();
    ASSERT_TRUE(test::read_ppm(test::data_path("golden/test640x480.ppm"), &frame_));
  }
  void TearDown() override { force_isa(best_isa()); }

  std::vector<std::uint64_t> blob_;
  std::size_t size_ = 0;
  DetectorModel model_;
  test::RgbImage frame_;
};

TEST_F(DetectorApi, ArenaBytesAreEnoughAtAnyBufferAlignment) {
  const std::size_t bytes = Detector::arena_bytes(model_, 640, 480);
  ASSERT_GT(bytes, 0u);
  std::vector<std::uint8_t> buffer(bytes + 64);
  for (std::size_t misalign : {0, 1, 17, 63}) {
    Detector d;
    ASSERT_EQ(d.init(model_, 640, 480, buffer.data() + misalign, bytes), Status::kOk) << misalign;
    Detections found;
    EXPECT_EQ(d.detect(frame_.view(), &found), Status::kOk);
    EXPECT_EQ(found.count, 4);
  }
  Detector d;
  EXPECT_EQ(d.init(model_, 640, 480, buffer.data(), bytes - 1), Status::kArenaTooSmall);
  EXPECT_FALSE(d.ready());
  // A larger maximum frame needs more memory; a smaller one less.
  EXPECT_GT(Detector::arena_bytes(model_, 1280, 960), bytes);
  EXPECT_LT(Detector::arena_bytes(model_, 320, 240), bytes);
}

TEST_F(DetectorApi, DetectNeverAllocates) {
  std::vector<std::uint8_t> buffer(Detector::arena_bytes(model_, 640, 480));
  Detector d;
  ASSERT_EQ(d.init(model_, 640, 480, buffer.data(), buffer.size()), Status::kOk);
  // Smaller frames and crops of the golden frame, strides larger than a row, both outputs.
  std::vector<Detection> out(64);
  for (Isa isa : kAllIsas) {
    if (!force_isa(isa)) continue;
    Detections found;
    int count = 0;
    ImageView crop = frame_.view();
    crop.width = 401;
    crop.height = 333;
    ImageView tiny = frame_.view();
    tiny.width = 50;  // below the model: no level, an error code, and still no allocation
    tiny.height = 120;
    test::AllocationScope scope;
    EXPECT_EQ(d.detect(frame_.view(), &found), Status::kOk);
    EXPECT_EQ(d.detect(crop, &found), Status::kOk);
    EXPECT_EQ(d.detect(frame_.view(), out.data(), static_cast<int>(out.size()), &count), Status::kOk);
    DetectOptions raw;
    raw.nms = false;
    EXPECT_EQ(d.detect(frame_.view(), &found, raw), Status::kOk);
    d.detect(tiny, &found);
    EXPECT_EQ(scope.allocations(), 0u) << isa_name(isa);
    EXPECT_EQ(count, 4);
  }
}

TEST_F(DetectorApi, FramesOfExactlyTheMaximumSizeAreAccepted) {
  // 569 x 430: the scale-1 level is nudged up (to 572 x 432 pixels), past the maximum frame.
  for (const auto& size : {std::pair<int, int>{569, 430}, {906, 438}, {463, 341}}) {
    test::RgbImage big;
    ASSERT_TRUE(test::read_ppm(test::data_path("golden/crop001501.ppm"), &big));
    ImageView v = big.view();
    v.width = size.first;
    v.height = size.second;
    std::vector<std::uint8_t> buffer(Detector::arena_bytes(model_, v.width, v.height));
    Detector d;
    ASSERT_EQ(d.init(model_, v.width, v.height, buffer.data(), buffer.size()), Status::kOk);
    Detections found;
    EXPECT_EQ(d.detect(v, &found), Status::kOk) << v.width << "x" << v.height;
  }
  // And a sweep of awkward sizes, each the detector's maximum.
  test::RgbImage big;
  ASSERT_TRUE(test::read_ppm(test::data_path("golden/crop001501.ppm"), &big));
  for (int w = 101; w <= 700; w += 53) {
    for (int h = 101; h <= 480; h += 47) {
      ImageView v = big.view();
      v.width = w;
      v.height = h;
      std::vector<std::uint8_t> buffer(Detector::arena_bytes(model_, w, h));
      Detector d;
      ASSERT_EQ(d.init(model_, w, h, buffer.data(), buffer.size()), Status::kOk);
      Detections found;
      EXPECT_EQ(d.detect(v, &found), Status::kOk) << w << "x" << h;
    }
  }
}

TEST_F(DetectorApi, WideAndTallFramesFitTheirOwnMaximumAndAnyNarrowerFrame) {
  // Scale nudging moves the long side by up to 0.75 * shrink * long / short pixels: at aspect
  // ratios >= 3.5 that exceeded a fixed headroom of shrink (371x106 made a 380x108 level).
  // Synthetic frames (a gradient), since crop001501 is not wide enough for 1060+ columns.
  for (const auto& size : {std::pair<int, int>{371, 106}, {4001, 203}, {399, 114}, {106, 371}, {203, 1601}}) {
    const int w = size.first, h = size.second;
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w) * h * 3);
    for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<std::uint8_t>((i * 7) % 251);
    std::vector<std::uint8_t> buffer(Detector::arena_bytes(model_, w, h));
    ASSERT_FALSE(buffer.empty()) << w << "x" << h;
    Detector d;
    ASSERT_EQ(d.init(model_, w, h, buffer.data(), buffer.size()), Status::kOk) << w << "x" << h;
    Detections found;
    EXPECT_EQ(d.detect(ImageView{pixels.data(), w, h, w * 3, PixelFormat::kRgb8}, &found), Status::kOk)
        << w << "x" << h;
  }
  // A frame with a more extreme aspect than the maximum itself: 640 x 100 inside 640 x 480.
  std::vector<std::uint8_t> buffer(Detector::arena_bytes(model_, 640, 480));
  Detector d;
  ASSERT_EQ(d.init(model_, 640, 480, buffer.data(), buffer.size()), Status::kOk);
  ImageView strip = frame_.view();
  strip.height = 100;
  Detections found;
  EXPECT_EQ(d.detect(strip, &found), Status::kOk);
}

TEST_F(DetectorApi, FailedReinitLeavesTheDetectorUnusable) {
  // After a failed init the previous buffer may already be freed: detect() must refuse.
  std::vector<std::uint8_t> buffer(Detector::arena_bytes(model_, 640, 480));
  Detector d;
  ASSERT_EQ(d.init(model_, 640, 480, buffer.data(), buffer.size()), Status::kOk);
  std::uint8_t small[1000];
  EXPECT_EQ(d.init(model_, 640, 480, small, sizeof small), Status::kArenaTooSmall);
  EXPECT_FALSE(d.ready());
  Detections found;
  EXPECT_EQ(d.detect(frame_.view(), &found), Status::kNotInitialised);
  EXPECT_EQ(d.init(model_, 640, 480, nullptr, buffer.size()), Status::kNullPointer);
  EXPECT_FALSE(d.ready());
}

TEST_F(DetectorApi, BadInputGetsAStatusNotACrash) {
  std::vector<std::uint8_t> buffer(Detector::arena_bytes(model_, 640, 480));
  Detector d;
  Detections found;
  EXPECT_EQ(d.detect(frame_.view(), &found), Status::kNotInitialised);
  ASSERT_EQ(d.init(model_, 640, 480, buffer.data(), buffer.size()), Status::kOk);
  ImageView v = frame_.view();
  v.data = nullptr;
  EXPECT_EQ(d.detect(v, &found), Status::kNullPointer);
  v = frame_.view();
  v.width = 0;
  EXPECT_EQ(d.detect(v, &found), Status::kBadImageSize);
  v = frame_.view();
  v.stride = 10;
  EXPECT_EQ(d.detect(v, &found), Status::kBadStride);
  v = frame_.view();
  v.width = 641;
  v.stride = 641 * 3;
  EXPECT_EQ(d.detect(v, &found), Status::kFrameTooLarge);
  EXPECT_EQ(d.detect(frame_.view(), nullptr), Status::kNullPointer);
  v = frame_.view();
  v.width = 30;
  v.height = 60;
  EXPECT_EQ(d.detect(v, &found), Status::kFrameTooSmall);
  EXPECT_EQ(found.count, 0);
  // Caller output too small: the count says how many there were.
  Detection two[2];
  int count = -1;
  EXPECT_EQ(d.detect(frame_.view(), two, 2, &count), Status::kOutputTooSmall);
  EXPECT_EQ(count, 4);
  // Init errors.
  Detector e;
  DetectorModel closed;
  EXPECT_EQ(e.init(closed, 640, 480, buffer.data(), buffer.size()), Status::kBadModel);
  EXPECT_EQ(e.init(model_, 0, 480, buffer.data(), buffer.size()), Status::kBadImageSize);
  EXPECT_EQ(e.init(model_, 640, 480, nullptr, buffer.size()), Status::kNullPointer);
  EXPECT_EQ(Detector::arena_bytes(closed, 640, 480), 0u);
}

TEST_F(DetectorApi, CandidateLimitIsReportedNotOverrun) {
  DetectorLimits limits;
  limits.max_candidates = 10;  // crop001501-like frames pass ~60 windows before NMS here
  std::vector<std::uint8_t> buffer(Detector::arena_bytes(model_, 640, 480, limits));
  Detector d;
  ASSERT_EQ(d.init(model_, 640, 480, buffer.data(), buffer.size(), limits), Status::kOk);
  Detections found;
  EXPECT_EQ(d.detect(frame_.view(), &found), Status::kOutputTooSmall);
}

TEST_F(DetectorApi, GeneralDepthPathGivesTheSameDetections) {
  // The same trees with the depth-2 flag cleared run through the general-depth kernel.
  std::vector<std::uint64_t> general(blob_);
  auto* bytes = reinterpret_cast<std::uint8_t*>(general.data());
  BlobReader r;
  ASSERT_EQ(r.open(bytes, size_, blob::kKindDetector), Status::kOk);
  BlobSection params;
  ASSERT_TRUE(r.find(detector_blob::kParams, &params));
  auto* p = reinterpret_cast<detector_blob::DetectorParams*>(bytes + (params.data - bytes));
  p->tree_depth = 0;
  const std::uint32_t crc = crc32(bytes + blob::kCrcStart, size_ - blob::kCrcStart);
  std::memcpy(bytes + 24, &crc, 4);
  DetectorModel general_model;
  ASSERT_EQ(general_model.open(bytes, size_), Status::kOk) << general_model.error();

  std::vector<std::uint8_t> b1(Detector::arena_bytes(model_, 640, 480)),
      b2(Detector::arena_bytes(general_model, 640, 480));
  Detector fast, slow;
  ASSERT_EQ(fast.init(model_, 640, 480, b1.data(), b1.size()), Status::kOk);
  ASSERT_EQ(slow.init(general_model, 640, 480, b2.data(), b2.size()), Status::kOk);
  DetectOptions raw;
  raw.nms = false;
  Detections a, b;
  ASSERT_EQ(fast.detect(frame_.view(), &a, raw), Status::kOk);
  ASSERT_EQ(slow.detect(frame_.view(), &b, raw), Status::kOk);
  ASSERT_EQ(a.count, b.count);
  ASSERT_GT(a.count, 4);
  for (int i = 0; i < a.count; ++i) EXPECT_EQ(std::memcmp(&a.items[i], &b.items[i], sizeof(Detection)), 0) << i;
}

}  // namespace
}  // namespace ubd
