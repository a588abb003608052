// Half-body window (--shape halfbody): where the head-top-to-waist object lies in the INRIA
// and MIT crops, and the mapping of its detection boxes back to the upper-body square
// (DESIGN.md section 6).
#include <gtest/gtest.h>

#include "models/eval/annotation.h"
#include "models/trainer/trainer_config.h"
#include "models/trainer/training_windows.h"
#include "tests/support/box_expect.h"
#include "tests/support/trainer_inputs.h"

namespace ubd::train {
namespace {

TEST(HalfBodyWindow, Geometry) {
  const WindowGeometry g = window_geometry(WindowShape::kHalfBody);
  test::expect_window_sizes(g, {48, 40, 72, 64, 18, 16});
  EXPECT_DOUBLE_EQ(g.pad_h(), 12.0);
  EXPECT_DOUBLE_EQ(g.pad_w(), 12.0);
}

TEST(HalfBodyWindow, InriaCropObjectIsHeadTopToWaist) {
  const WindowGeometry g = window_geometry(WindowShape::kHalfBody);
  // 96x160 INRIA crop: person 96 px tall from row 32, centred at x = 48.
  const Box ob = object_box(WindowShape::kHalfBody, g, 96, 160);
  EXPECT_NEAR(ob.h, 48.f, 1e-4);
  EXPECT_NEAR(ob.w, 40.f, 1e-4);
  EXPECT_FLOAT_EQ(ob.y, 32.f);
  EXPECT_FLOAT_EQ(ob.x + ob.w / 2, 48.f);
  const Box pw = padded_window(ob, g);
  EXPECT_NEAR(pw.y, 20.f, 1e-4);
  EXPECT_NEAR(pw.h, 72.f, 1e-4);
  EXPECT_NEAR(pw.x, 16.f, 1e-4);
  // 64x128 MIT crop (head top at row 16): the padded window lies inside the crop.
  const Box pm = padded_window(object_box(WindowShape::kHalfBody, g, 64, 128), g);
  EXPECT_GE(pm.x, -1.f);
  EXPECT_GE(pm.y, -1.f);
  EXPECT_LE(pm.x + pm.w, 65.f);
  EXPECT_LE(pm.y + pm.h, 129.f);
}

TEST(HalfBodyWindow, DetectionMapsBackToTheUpperBodySquare) {
  const WindowGeometry g = window_geometry(WindowShape::kHalfBody);
  for (int w : {64, 96}) {
    const int h = w == 64 ? 128 : 160;
    const Box ub = half_body_to_upper_body(object_box(WindowShape::kHalfBody, g, w, h));
    const Box truth = inria_upper_body(w, h);
    ubd::test::expect_box_near(ub, truth, 1e-3);
  }
  // A detection of height h: square side 0.82 h, same top, same centre.
  const Box ub = half_body_to_upper_body(Box{100.f, 50.f, 100.f, 120.f});
  EXPECT_NEAR(ub.w, 0.82f * 120.f, 1e-3);
  EXPECT_FLOAT_EQ(ub.y, 50.f);
  EXPECT_NEAR(ub.x + ub.w / 2, 150.f, 1e-3);
}

TEST(HalfBodyWindow, PartNegativesAreHalfBodiesOfTheUpperBodyParts) {
  const WindowGeometry g = window_geometry(WindowShape::kHalfBody);
  const Box square = inria_upper_body(96, 160);
  for (const Box& sq : nested_part_squares(square)) {
    const Box hb = upper_body_to_half_body(sq, g);
    EXPECT_NEAR(hb.h / hb.w, 48.0 / 40.0, 1e-4);
    EXPECT_FLOAT_EQ(hb.y, sq.y);
    const Box back = half_body_to_upper_body(hb);
    EXPECT_NEAR(back.w, sq.w, 1e-3);
  }
}

}  // namespace
}  // namespace ubd::train
