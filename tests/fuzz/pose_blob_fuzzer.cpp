// libFuzzer target: the pose blob. The first byte is a mode (bit 0: recompute the CRC so that
// mutations reach the pose checks behind it). A blob PoseModel accepts is given to a
// PoseClassifier and run on one box of a synthetic frame: scores must be finite and the label
// one of the 8 classes, whatever the (valid) blob holds.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "engine/pose/pose_classifier.h"
#include "engine/pose/pose_model.h"
#include "platform/arena.h"
#include "tests/fuzz/fuzz_blob_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  ubd::fuzz::FuzzBlob blob(data, size);
  ubd::PoseModel model;
  if (model.open(blob.bytes(), blob.size()) != ubd::Status::kOk) return 0;
  std::vector<std::uint8_t> arena_buf(ubd::PoseClassifier::arena_bytes(model));
  ubd::Arena arena(arena_buf.data(), arena_buf.size());
  ubd::PoseClassifier classifier;
  if (classifier.init(model, arena) != ubd::Status::kOk) return 0;
  constexpr int kW = 96, kH = 96;
  std::vector<std::uint8_t> pixels(kW * kH * 3);
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<std::uint8_t>(i * 37 + (i >> 7));
  const ubd::ImageView frame{pixels.data(), kW, kH, kW * 3, ubd::PixelFormat::kRgb8};
  ubd::PoseResult r;
  if (classifier.classify(frame, ubd::Box{8, 8, 64, 64}, &r) == ubd::Status::kOk) {
    if (static_cast<int>(r.label) < 0 || static_cast<int>(r.label) >= ubd::kPoseClassCount) std::abort();
    for (int k = 0; k < ubd::kPoseClassCount; ++k)
      if (!std::isfinite(r.scores[k])) std::abort();
  }
  return 0;
}
