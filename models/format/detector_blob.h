// Offline builder of detector blobs (the sections of engine/detect/detector_format.h):
// used by the toolbox importer and by our own trainer. The engine's DetectorModel is the
// judge of validity; build_detector_blob() runs it and refuses to emit a blob it rejects.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/detect/detector_format.h"

namespace ubd {

struct DetectorModelData {
  detector_blob::DetectorParams params{};
  std::vector<detector_blob::FeatureRef> features;  // T*K
  std::vector<float> thresholds;                    // T*K
  std::vector<std::uint32_t> children;              // T*K, 0 = leaf, else tree-local left child
  std::vector<float> values;                        // T*K
  std::vector<float> stage_thresholds;              // T
};

// Params with the toolbox's ACF defaults (LUV + M + 6 orientations, shrink 4, 8 scales per
// octave, 7 approximated, greedy NMS over the smaller box at 0.65); callers fill in the rest.
detector_blob::DetectorParams default_detector_params();

// The blob bytes, or an empty vector and `error` when the engine would reject the model.
std::vector<std::uint8_t> build_detector_blob(const DetectorModelData& model, std::string* error);

// `bytes` when the engine's DetectorModel opens them (a detector or a bundle; from an 8-byte
// aligned copy, as the engine reads sections in place), else an empty vector and `error`.
std::vector<std::uint8_t> engine_accepted_blob(std::vector<std::uint8_t> bytes, std::string* error);

// Builds the model's blob and writes it complete or not at all (a temporary file beside `path`,
// renamed when whole: an earlier file stays until then); `bytes` is its size. False with
// `error`: `invalid_prefix` and the reason when the engine rejects the model, else why the
// file could not be written.
bool write_detector_blob(const DetectorModelData& model, const std::string& path, const std::string& invalid_prefix,
                         std::size_t* bytes, std::string* error);

}  // namespace ubd
