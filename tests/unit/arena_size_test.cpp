// Arena sizes pinned: the bytes Detector::arena_bytes() and PoseClassifier::arena_bytes() ask
// for with the shipped models (640x480 frames for the detectors). The engine allocates nothing
// after init, so this is all the memory a caller must provide; a change that moves it silently
// changes what embedded users budget for. When a change moves a figure on purpose, update the
// constant here and say so (with the old and new bytes) in the commit message and the model
// card's memory figure, if it quotes one.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "engine/detect/detector.h"
#include "engine/pose/pose_classifier.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

constexpr int kWidth = 640, kHeight = 480;

// The arenas hold pointer-sized tables, so 32-bit targets (armhf) need a little less.
constexpr bool k64Bit = sizeof(void*) == 8;
constexpr std::size_t kAcfInriaBytes = k64Bit ? 16227008 : 16222784;
constexpr std::size_t kDefaultBundleBytes = k64Bit ? 18725568 : 18720704;
constexpr std::size_t kPoseBytes = k64Bit ? 166400 : 166208;

// A shipped model file, 8-byte aligned as the models read it in place.
std::vector<std::uint64_t> read_shipped(const std::string& name, std::size_t* size) {
  const std::vector<std::uint8_t> bytes = test::read_bytes(test::data_path("../models/shipped/" + name));
  std::vector<std::uint64_t> aligned(bytes.size() / 8 + 1);
  if (!bytes.empty()) std::memcpy(aligned.data(), bytes.data(), bytes.size());
  *size = bytes.size();
  return aligned;
}

std::size_t detector_bytes(const std::string& name) {
  std::size_t size = 0;
  const std::vector<std::uint64_t> blob = read_shipped(name, &size);
  EXPECT_GT(size, 0u) << name;
  DetectorModel model;
  EXPECT_EQ(model.open(blob.data(), size), Status::kOk) << name << ": " << model.error();
  return Detector::arena_bytes(model, kWidth, kHeight);
}

const char* const kWhatToDo =
    " bytes. If the change means to move the arena, update the pinned figure in tests/unit/arena_size_test.cpp "
    "and give the old and new figures in the commit message; otherwise it grew by accident.";

TEST(ArenaSize, ImportedAcfInriaAt640x480) {
  const std::size_t bytes = detector_bytes("acfinria.ubm");
  EXPECT_EQ(bytes, kAcfInriaBytes) << "acfinria.ubm at 640x480 now needs " << bytes << kWhatToDo;
}

TEST(ArenaSize, DefaultBundleAt640x480) {
  const std::size_t bytes = detector_bytes("ubd_default.ubm");
  EXPECT_EQ(bytes, kDefaultBundleBytes) << "ubd_default.ubm at 640x480 now needs " << bytes << kWhatToDo;
}

TEST(ArenaSize, PoseClassifier) {
  std::size_t size = 0;
  const std::vector<std::uint64_t> blob = read_shipped("pose.ubm", &size);
  ASSERT_GT(size, 0u);
  PoseModel model;
  ASSERT_EQ(model.open(blob.data(), size), Status::kOk) << model.error();
  const std::size_t bytes = PoseClassifier::arena_bytes(model);
  EXPECT_EQ(bytes, kPoseBytes) << "pose.ubm now needs " << bytes << kWhatToDo;
}

}  // namespace
}  // namespace ubd
