// Writes a pose-classifier blob (models/format/POSE_BLOB.md) from a dictionary's factored
// pseudoinverse (or ridge solution), in the container of models/format/blob_writer.h.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/pose/pose_feature_set.h"
#include "models/pose/linear_classifier.h"
#include "models/pose/src_classifier.h"

namespace ubd::pose {

// mirror_average: the engine also classifies the flipped crop (SolverOptions::mirror_test).
// decision: the rule the engine applies; the residual rules also store W (factors.subspace_atoms).
std::vector<std::uint8_t> pose_blob_bytes(const PoseFeatureSpec& spec, const Dictionary& dict,
                                          const PinvFactors& factors, bool mirror_average = false,
                                          PoseDecision decision = PoseDecision::kShare);
bool write_pose_blob(const std::string& path, const PoseFeatureSpec& spec, const Dictionary& dict,
                     const PinvFactors& factors, bool mirror_average, PoseDecision decision, std::string* error);

// The linear solver's blob (weights 8 x dims, bias 8).
std::vector<std::uint8_t> pose_linear_blob_bytes(const PoseFeatureSpec& spec, const LinearModel& model,
                                                 bool mirror_average);

// Writes `bytes` to path through a temporary file in the same directory renamed over it, so a
// failed run leaves no half-written file.
bool write_file_atomically(const std::string& path, const std::vector<std::uint8_t>& bytes, std::string* error);

}  // namespace ubd::pose
