// Field-by-field comparisons of boxes, each field its own expectation (a failure names it).
#pragma once

#include <gtest/gtest.h>

#include "engine/core/box.h"

namespace ubd::test {

// x, y, w and h each within `tolerance` of the expected box's.
inline void expect_box_near(const Box& got, const Box& want, double tolerance) {
  EXPECT_NEAR(got.x, want.x, tolerance) << "x";
  EXPECT_NEAR(got.y, want.y, tolerance) << "y";
  EXPECT_NEAR(got.w, want.w, tolerance) << "w";
  EXPECT_NEAR(got.h, want.h, tolerance) << "h";
}

// x, y, w and h each equal to the expected box's within 4 ULPs (EXPECT_FLOAT_EQ).
inline void expect_box_float_eq(const Box& got, const Box& want) {
  EXPECT_FLOAT_EQ(got.x, want.x) << "x";
  EXPECT_FLOAT_EQ(got.y, want.y) << "y";
  EXPECT_FLOAT_EQ(got.w, want.w) << "w";
  EXPECT_FLOAT_EQ(got.h, want.h) << "h";
}

}  // namespace ubd::test
