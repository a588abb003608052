// PASCAL v1.00 annotation reading on the hand-made fixture tests/golden/pascal_fixture/.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "engine/core/upper_body.h"
#include "models/eval/annotation.h"
#include "tests/support/box_expect.h"
#include "tests/support/test_data.h"
#include "tests/support/temp_path.h"

namespace ubd::eval {
namespace {

const std::string kRoot = ubd::test::data_path("golden/pascal_fixture");

// Reads the fixture's Annotation/<name> into `img` (a failure with the reason when it cannot).
void read_fixture(const std::string& name, AnnotatedImage* img) {
  std::string err;
  ASSERT_TRUE(read_pascal_annotation(kRoot + "/Annotation/" + name, kRoot, img, &err)) << err;
}

TEST(PascalAnnotation, PennFudanStyleBoxesBecomeZeroBasedContinuous) {
  AnnotatedImage img;
  ASSERT_NO_FATAL_FAILURE(read_fixture("street01.txt", &img));
  EXPECT_EQ(img.width, 64);
  EXPECT_EQ(img.height, 48);
  ASSERT_EQ(img.persons.size(), 2u);
  // (1,1)-(20,40), 1-based inclusive -> [0, 20] x [0, 40]: x 0, y 0, w 20, h 40.
  ubd::test::expect_box_float_eq(img.persons[0], Box{0.f, 0.f, 20.f, 40.f});
  // (31,9)-(50,48) -> x 30, y 8, w 20, h 40.
  ubd::test::expect_box_float_eq(img.persons[1], Box{30.f, 8.f, 20.f, 40.f});
  // "PennFudanPed/PNGImages/street01.png" resolves by base name under PNGImages/.
  EXPECT_NE(img.image_path.find("PNGImages/street01.png"), std::string::npos);
}

TEST(PascalAnnotation, InriaStyleWithCrlfAndCentrePoint) {
  AnnotatedImage img;
  ASSERT_NO_FATAL_FAILURE(read_fixture("crop000001.txt", &img));
  EXPECT_EQ(img.width, 32);
  EXPECT_EQ(img.height, 40);
  ASSERT_EQ(img.persons.size(), 1u);  // the centre-point line is not a box
  // (6,3)-(25,37) -> x 5, y 2, w 20, h 35.
  ubd::test::expect_box_float_eq(img.persons[0], Box{5.f, 2.f, 20.f, 35.f});
  EXPECT_NE(img.image_path.find("crop000001.png"), std::string::npos);
}

TEST(PascalAnnotation, UpperBodySquareFollowsDesignSection6) {
  // Person of height 40 at x 30..50: side 0.41*40 = 16.4, top at the box top, centred on
  // column 40: x = 40 - 8.2 = 31.8.
  const Box ub = person_upper_body(Box{30.f, 8.f, 20.f, 40.f});
  EXPECT_NEAR(ub.w, 16.4f, 1e-5);
  EXPECT_NEAR(ub.h, 16.4f, 1e-5);
  EXPECT_NEAR(ub.x, 31.8f, 1e-5);
  EXPECT_FLOAT_EQ(ub.y, 8.f);
}

TEST(PascalAnnotation, DatasetFollowsListOrder) {
  std::vector<AnnotatedImage> set;
  std::string err;
  ASSERT_TRUE(read_pascal_dataset(kRoot, &set, &err)) << err;
  ASSERT_EQ(set.size(), 2u);
  EXPECT_EQ(set[0].persons.size(), 2u);  // street01 first, as list.txt says
  EXPECT_EQ(set[1].persons.size(), 1u);
}

TEST(PascalAnnotation, RefusesMissingFilesAndBadBoxes) {
  AnnotatedImage img;
  std::string err;
  EXPECT_FALSE(read_pascal_annotation(kRoot + "/Annotation/nope.txt", kRoot, &img, &err));
  EXPECT_NE(err.find("cannot open"), std::string::npos);

  const std::string bad = test::temp_path("bad_box.txt");
  std::ofstream(bad) << "Image size (X x Y x C) : 10 x 10 x 3\n"
                        "Bounding box for object 1 \"PASperson\" (Xmin, Ymin) - (Xmax, Ymax) : (5, 5) - (x, 9)\n";
  EXPECT_FALSE(read_pascal_annotation(bad, kRoot, &img, &err));
  EXPECT_NE(err.find(":2: unreadable bounding box"), std::string::npos) << err;

  std::vector<AnnotatedImage> set;
  EXPECT_FALSE(read_pascal_dataset(test::temp_path("no_such_dataset"), &set, &err));
  EXPECT_NE(err.find("no Annotation/"), std::string::npos);
}

}  // namespace
}  // namespace ubd::eval
