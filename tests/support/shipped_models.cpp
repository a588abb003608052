#include "tests/support/shipped_models.h"

#include "tests/support/test_data.h"

namespace ubd::test {

::testing::AssertionResult open_shipped_models(ShippedModels* out) {
  out->detector_blob = read_bytes(data_path("../models/shipped/ubd_default.ubm"));
  out->pose_blob = read_bytes(data_path("../models/shipped/pose.ubm"));
  if (out->detector_blob.empty()) return ::testing::AssertionFailure() << "ubd_default.ubm unreadable";
  if (out->pose_blob.empty()) return ::testing::AssertionFailure() << "pose.ubm unreadable";
  if (out->detector.open(out->detector_blob.data(), out->detector_blob.size()) != Status::kOk)
    return ::testing::AssertionFailure() << "ubd_default.ubm: " << out->detector.error();
  if (out->pose.open(out->pose_blob.data(), out->pose_blob.size()) != Status::kOk)
    return ::testing::AssertionFailure() << "pose.ubm: " << out->pose.error();
  return ::testing::AssertionSuccess();
}

}  // namespace ubd::test
