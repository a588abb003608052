// The shipped default detector and pose classifier (models/shipped/ubd_default.ubm, pose.ubm),
// read and opened in place: the set-up of the tests that run the whole pipeline.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "engine/detect/detector_model.h"
#include "engine/pose/pose_model.h"

namespace ubd::test {

struct ShippedModels {
  std::vector<std::uint8_t> detector_blob, pose_blob;  // the models view these bytes
  DetectorModel detector;
  PoseModel pose;
};

// Fails (with the reason) when a blob is missing or a model refuses it.
::testing::AssertionResult open_shipped_models(ShippedModels* out);

}  // namespace ubd::test
