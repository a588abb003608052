// A parameterised fixture that runs each test body with one ISA forced (every ISA of kAllIsas
// that this binary and CPU have; the others skip) and puts the active ISA back afterwards.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "simd/isa.h"
#include "tests/support/isa_under_test.h"

namespace ubd::test {

class ForcedIsaTest : public ::testing::TestWithParam<Isa> {
 protected:
  void SetUp() override {
    if (!force_isa(GetParam())) GTEST_SKIP() << isa_name(GetParam()) << " not available";
  }

 private:
  RestoreIsa restore_;
};

// Test names by ISA ("EveryIsa/Fixture.Test/avx2") for INSTANTIATE_TEST_SUITE_P.
inline std::string isa_test_name(const ::testing::TestParamInfo<Isa>& info) { return isa_name(info.param); }

}  // namespace ubd::test
