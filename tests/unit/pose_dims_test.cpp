// The pose feature sizes must equal the paper's Table 1 (DESIGN.md section 5).
#include <gtest/gtest.h>

#include "engine/pose/pose_class.h"
#include "engine/pose/pose_feature_set.h"

namespace ubd {
namespace {

TEST(PoseDims, EqualThePapersTable1) {
  using K = PoseFeatureKind;
  EXPECT_EQ(pose_feature_dims({K::kHog, false}), 756);
  EXPECT_EQ(pose_feature_dims({K::kGmHog, false}), 1792);
  EXPECT_EQ(pose_feature_dims({K::kGreyGmHog, false}), 2048);
  EXPECT_EQ(pose_feature_dims({K::kGreyGmHogLbp, false}), 2304);
  EXPECT_EQ(pose_feature_dims({K::kGmHogLbp, false}), 2048);
  EXPECT_EQ(pose_feature_dims({K::kGmHog, true}), 2352);
  EXPECT_EQ(pose_feature_dims({K::kGreyGmHog, true}), 2688);
  EXPECT_EQ(pose_feature_dims({K::kGreyGmHogLbp, true}), 3024);
  EXPECT_EQ(pose_feature_dims({K::kGmHogLbp, true}), 2688);
  EXPECT_EQ(pose_feature_dims({K::kHog, true}), 0) << "HOG has no multiscale variant";
}

TEST(PoseDims, ChannelSetsOfTheVariants) {
  using K = PoseFeatureKind;
  EXPECT_EQ(pose_channel_config(K::kGmHog).channel_count(), 7);
  EXPECT_EQ(pose_channel_config(K::kGreyGmHog).channel_count(), 8);
  EXPECT_EQ(pose_channel_config(K::kGreyGmHogLbp).channel_count(), 9);
  EXPECT_EQ(pose_channel_config(K::kGmHogLbp).channel_count(), 8);
  EXPECT_EQ(pose_channel_config(K::kGreyGmHog).color, ColorMode::kGray);
  EXPECT_EQ(pose_channel_config(K::kGmHogLbp).color, ColorMode::kNone);
  EXPECT_TRUE(pose_channel_config(K::kGmHogLbp).lbp);
}

TEST(PoseDims, NamesRoundTrip) {
  for (int k = 0; k < kPoseFeatureKindCount; ++k)
    for (bool ms : {false, true}) {
      const PoseFeatureSpec s{static_cast<PoseFeatureKind>(k), ms};
      if (!pose_feature_spec_valid(s)) continue;
      PoseFeatureSpec back;
      ASSERT_TRUE(parse_pose_feature_name(pose_feature_name(s), &back)) << pose_feature_name(s);
      EXPECT_EQ(back.kind, s.kind);
      EXPECT_EQ(back.multiscale, s.multiscale);
    }
  PoseFeatureSpec s;
  EXPECT_FALSE(parse_pose_feature_name("ms-hog", &s));
  EXPECT_FALSE(parse_pose_feature_name("e", &s));
}

TEST(PoseClasses, MirrorSwapsEastAndWest) {
  EXPECT_EQ(mirrored_pose_class(static_cast<int>(PoseClass::E)), static_cast<int>(PoseClass::W));
  EXPECT_EQ(mirrored_pose_class(static_cast<int>(PoseClass::NE)), static_cast<int>(PoseClass::NW));
  EXPECT_EQ(mirrored_pose_class(static_cast<int>(PoseClass::SE)), static_cast<int>(PoseClass::SW));
  EXPECT_EQ(mirrored_pose_class(static_cast<int>(PoseClass::N)), static_cast<int>(PoseClass::N));
  EXPECT_EQ(mirrored_pose_class(static_cast<int>(PoseClass::S)), static_cast<int>(PoseClass::S));
  for (int k = 0; k < kPoseClassCount; ++k) EXPECT_EQ(mirrored_pose_class(mirrored_pose_class(k)), k);
}

TEST(PoseClasses, AdjacencyWrapsRoundTheCompass) {
  EXPECT_TRUE(pose_classes_adjacent(static_cast<int>(PoseClass::N), static_cast<int>(PoseClass::NW)));
  EXPECT_TRUE(pose_classes_adjacent(static_cast<int>(PoseClass::S), static_cast<int>(PoseClass::SE)));
  EXPECT_FALSE(pose_classes_adjacent(static_cast<int>(PoseClass::N), static_cast<int>(PoseClass::E)));
  EXPECT_EQ(parse_pose_class("SW"), static_cast<int>(PoseClass::SW));
  EXPECT_EQ(parse_pose_class("?"), -1);
}

}  // namespace
}  // namespace ubd
