// libFuzzer target: the whole detector path on a hostile but valid model. Input: 4 bytes of frame
// parameters (width, height, pixel seed, ISA) then a detector blob (its CRC recomputed, so
// mutations reach the model checks). A blob the model view accepts is sized
// (Detector::arena_bytes), initialised and run on a small synthetic frame: pyramid, channel
// kernels, cascade and NMS under ASan/UBSan, with the ISA chosen by the input. Every detection
// must be finite, of positive size and from an existing member, and their count within the limit.
// Regression seed: seeds/regression_bundle_leaf_overflow.ubm (a leaf near FLT_MAX in a bundle
// member, both CRCs valid: infinite scores until leaf values were bounded).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "engine/blob/blob_format.h"
#include "engine/detect/detector.h"
#include "engine/detect/detector_model.h"
#include "simd/isa.h"
#include "tests/fuzz/fuzz_blob_input.h"

namespace {

bool box_ok(const ubd::Box& b) {
  return std::isfinite(b.x) && std::isfinite(b.y) && std::isfinite(b.w) && std::isfinite(b.h) && b.w > 0 && b.h > 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4 + ubd::blob::kHeaderBytes) return 0;
  const int width = 32 + data[0];         // 32..287
  const int height = 32 + data[1] % 224;  // 32..255
  std::uint32_t seed = data[2] * 2654435761u + 1;
  static const ubd::Isa kIsas[] = {ubd::Isa::Scalar, ubd::Isa::Sse41, ubd::Isa::Avx2, ubd::Isa::Avx512};
  const ubd::Isa isa = kIsas[data[3] % 4];
  data += 4;
  size -= 4;
  std::vector<std::uint64_t> storage(size / 8 + 1);
  auto* bytes = reinterpret_cast<std::uint8_t*>(storage.data());
  std::memcpy(bytes, data, size);
  ubd::fuzz::reseal_crc(bytes, size);

  ubd::DetectorModel model;
  if (model.open(bytes, size) != ubd::Status::kOk) return 0;
  if (!ubd::force_isa(isa)) ubd::force_isa(ubd::Isa::Scalar);
  const std::size_t arena = ubd::Detector::arena_bytes(model, width, height);
  if (arena == 0 || arena > (256u << 20)) return 0;
  std::vector<std::uint8_t> buffer(arena);
  ubd::Detector det;
  if (det.init(model, width, height, buffer.data(), buffer.size()) != ubd::Status::kOk) return 0;
  // A frame with structure (gradients in both directions) so the cascade sees varied features.
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) * height * 3);
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    seed = seed * 1664525u + 1013904223u;
    pixels[i] = static_cast<std::uint8_t>((seed >> 24) ^ (i / 3 % width) ^ (i / (3 * width)));
  }
  const ubd::ImageView frame{pixels.data(), width, height, width * 3, ubd::PixelFormat::kRgb8};
  ubd::Detections found;
  const ubd::Status s = det.detect(frame, &found);
  if (s == ubd::Status::kInternalError) std::abort();  // an arena sized at init did not hold the frame
  if (s == ubd::Status::kOk) {
    if (found.count < 0 || found.count > ubd::DetectorLimits().max_candidates) std::abort();
    for (int i = 0; i < found.count; ++i) {
      const ubd::Detection& d = found.items[i];
      if (!std::isfinite(d.score) || !box_ok(d.box) || !box_ok(d.source)) std::abort();
      if (d.member < 0 || d.member >= model.member_count()) std::abort();
    }
  }
  return 0;
}
