// `ubd blob-to-c` output, compiled by the system C compiler into a shared object and loaded:
// the engine opens the model directly on the linked const array (in place, 64-byte aligned).
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "engine/detect/detector_model.h"
#include "engine/cli/blob_c_array.h"
#include "tests/support/test_data.h"
#include "tests/support/temp_path.h"

namespace ubd {
namespace {

TEST(BlobCArray, IdentifierCheck) {
  EXPECT_TRUE(is_c_identifier("acfinria_model"));
  EXPECT_TRUE(is_c_identifier("_m2"));
  EXPECT_FALSE(is_c_identifier("2model"));
  EXPECT_FALSE(is_c_identifier("my-model"));
  EXPECT_FALSE(is_c_identifier(""));
}

TEST(BlobCArray, EngineLoadsTheLinkedArrayInPlace) {
  const std::vector<std::uint8_t> blob = test::read_bytes(test::data_path("../models/shipped/acfinria.ubm"));
  ASSERT_FALSE(blob.empty());
  const std::string c_path = test::temp_path("blob_array.c"), so_path = test::temp_path("blob_array.so");
  {
    std::ofstream out(c_path);
    out << blob_to_c_source(blob, "ubd_test_model", "acfinria.ubm");
  }
  const std::string cmd = "cc -shared -fPIC -O0 -o " + so_path + " " + c_path;
  if (std::system(("command -v cc > /dev/null 2>&1")) != 0) GTEST_SKIP() << "no C compiler to build the array";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;

  void* lib = dlopen(so_path.c_str(), RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(lib, nullptr) << dlerror();
  const auto* array = static_cast<const unsigned char*>(dlsym(lib, "ubd_test_model"));
  const auto* size = static_cast<const unsigned long*>(dlsym(lib, "ubd_test_model_size"));
  ASSERT_NE(array, nullptr);
  ASSERT_NE(size, nullptr);
  EXPECT_EQ(*size, blob.size());
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(array) % 64, 0u) << "array not 64-byte aligned";

  DetectorModel model;
  ASSERT_EQ(model.open(array, *size), Status::kOk) << model.error();
  EXPECT_EQ(model.tree_count(), 2048);
  // In place: the model's arrays live inside the linked array, not in a copy.
  const auto* thresholds = reinterpret_cast<const unsigned char*>(model.thresholds());
  EXPECT_GE(thresholds, array);
  EXPECT_LT(thresholds, array + *size);
  dlclose(lib);
}

}  // namespace
}  // namespace ubd
