// Offline pose data: TUD Multiview layout reader on the checked-in fixture, upper-body
// squares, mirroring, and (when ../shared/data is present) the real label files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sys/stat.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "engine/pose/pose_class.h"
#include "models/pose/pose_samples.h"
#include "models/pose/tud_multiview.h"
#include "tests/support/test_data.h"

namespace ubd::pose {
namespace {

const std::string kFixture = test::data_path("golden/tud_fixture");

TEST(TudReader, TrainListsTakeTheirClassFromTheFileNumber) {
  std::vector<PoseSample> s;
  std::string error;
  ASSERT_TRUE(read_tud_split(kFixture, TudSplit::kTrain, default_tud_class_map(), 0, &s, &error)) << error;
  ASSERT_EQ(s.size(), 10u);  // one per list, plus two more in list 3
  const TudClassMap map = default_tud_class_map();
  std::set<int> groups;
  for (const auto& x : s) groups.insert(x.group);
  EXPECT_EQ(groups.size(), s.size()) << "every TUD sample is its own group";
  // First sample of list 1: full-body box (10, 101)-(60, 201) -> 41 px square at the top.
  EXPECT_EQ(s[0].label, map[0]);
  EXPECT_EQ(s[0].image, kFixture + "/train/img_1_a.png");
  EXPECT_FLOAT_EQ(s[0].box.w, 0.41f * 100);
  EXPECT_FLOAT_EQ(s[0].box.y, 101);
  EXPECT_FLOAT_EQ(s[0].box.x + s[0].box.w / 2, 35);
  // List 3 has three rects; the one without a silhouette takes the list's class.
  int in3 = 0;
  for (const auto& x : s) in3 += x.label == map[2];
  EXPECT_EQ(in3, 3);
  EXPECT_EQ(s[0].source, PoseSource::kTud);
  EXPECT_FALSE(s[0].mirrored);
}

TEST(TudReader, TestListCarriesPerRectClasses) {
  std::vector<PoseSample> s;
  std::string error;
  const TudClassMap map = default_tud_class_map();
  ASSERT_TRUE(read_tud_split(kFixture, TudSplit::kTest, map, 100, &s, &error)) << error;
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].label, map[0]);
  EXPECT_EQ(s[1].label, map[4]);
  EXPECT_EQ(s[2].label, map[2]);
  EXPECT_EQ(s[2].image, kFixture + "/test/t2.png");
  EXPECT_EQ(s[0].group, 100);
  std::vector<PoseSample> v;
  ASSERT_TRUE(read_tud_split(kFixture, TudSplit::kValidate, map, 0, &v, &error)) << error;
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].label, map[6]);
}

TEST(TudReader, DefaultMapGoesRoundTheCompassAndCanBeReplaced) {
  const TudClassMap m = default_tud_class_map();
  std::set<int> distinct(m.begin(), m.end());
  EXPECT_EQ(distinct.size(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_TRUE(pose_classes_adjacent(m[i], m[(i + 1) % 8])) << i;
  TudClassMap other;
  ASSERT_TRUE(parse_tud_class_map("S,SW,W,NW,N,NE,E,SE", &other));
  EXPECT_EQ(other[0], static_cast<int>(PoseClass::S));
  EXPECT_FALSE(parse_tud_class_map("S,SW,W", &other));
  EXPECT_FALSE(parse_tud_class_map("S,SW,W,NW,N,NE,E,XX", &other));
}

TEST(TudReader, ContradictingSilhouetteAndMissingFilesAreErrors) {
  std::vector<PoseSample> s;
  std::string error;
  EXPECT_FALSE(read_tud_annotation_list(kFixture, "bad_mismatch.al", 2, default_tud_class_map(), 0, &s, &error));
  EXPECT_NE(error.find("silhouette id 4"), std::string::npos) << error;
  EXPECT_FALSE(read_tud_annotation_list(kFixture, "no_such.al", 0, default_tud_class_map(), 0, &s, &error));
  EXPECT_NE(error.find("cannot read"), std::string::npos);
}

TEST(PoseSamples, MirrorsSwapLabelsAndKeepGroups) {
  std::vector<PoseSample> s(2);
  s[0].label = static_cast<int>(PoseClass::E);
  s[0].group = 7;
  s[1].label = static_cast<int>(PoseClass::NW);
  s[1].group = 8;
  add_mirrors(&s);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[2].label, static_cast<int>(PoseClass::W));
  EXPECT_EQ(s[3].label, static_cast<int>(PoseClass::NE));
  EXPECT_TRUE(s[2].mirrored);
  EXPECT_EQ(s[2].group, 7);
  EXPECT_EQ(max_group(s), 8);
}

TEST(PoseSamples, RealLabelFilesAndTheirUpperBodySquares) {
  const std::string root = test::shared_path("data");
  if (root.empty()) GTEST_SKIP() << "../shared/data not present";
  std::vector<PoseSample> inria, viper, pf;
  std::string error;
  ASSERT_TRUE(read_inria_pose(root, 0, &inria, &error)) << error;
  ASSERT_TRUE(read_viper_pose(root, 10000, &viper, &error)) << error;
  ASSERT_TRUE(read_pennfudan_dev_pose(root, 20000, &pf, &error)) << error;
  // data/README counts minus the '?' and 'x' rows.
  EXPECT_EQ(inria.size(), 1208u - 85u - 5u);
  EXPECT_EQ(viper.size(), 1264u - 8u);
  EXPECT_EQ(pf.size(), 213u - 6u);
  // INRIA upper body: about x 28..68, y 32..71 (README).
  EXPECT_NEAR(inria[0].box.x, 28.3, 0.5);
  EXPECT_NEAR(inria[0].box.y + inria[0].box.h, 71.4, 0.5);
  // VIPeR: both views of a person share the group.
  std::set<int> groups;
  for (const auto& s : viper) groups.insert(s.group);
  EXPECT_LT(groups.size(), viper.size());
  EXPECT_GE(groups.size(), 600u);
  // Penn-Fudan FudanPed00001 person 1: (160,182)-(302,431), 1-based inclusive.
  EXPECT_NEAR(pf[0].box.w, 0.41 * 250, 1e-3);
  EXPECT_NEAR(pf[0].box.y, 181, 1e-4);
  EXPECT_NEAR(pf[0].box.x + pf[0].box.w / 2, 230.5, 1e-3);
  EXPECT_EQ(pf[0].label, static_cast<int>(PoseClass::SW));
}

TEST(PetaReader, RealLabelsGroupsAndGeometry) {
  const std::string root = test::shared_path("data");
  if (root.empty()) GTEST_SKIP() << "../shared/data not present";
  std::vector<PoseSample> peta;
  std::string error;
  ASSERT_TRUE(read_peta_pose(root, 0, &peta, &error)) << error;
  EXPECT_EQ(peta.size(), 1537u - 138u - 54u);  // data/README: minus '?' and 'x'
  std::set<int> town_groups;
  std::size_t town = 0;
  for (const PoseSample& s : peta) {
    if (s.source == PoseSource::kTownCentre) ++town, town_groups.insert(s.group);
    if (s.source == PoseSource::kCuhk) {  // every CUHK crop is 80x160
      EXPECT_NEAR(s.box.w, 0.41 * 0.91 * 160, 1e-3);
      EXPECT_NEAR(s.box.y, 0.055 * 160, 1e-3);
      EXPECT_NEAR(s.box.x + s.box.w / 2, 40, 1e-3);
    }
  }
  EXPECT_GT(town, 0u);
  EXPECT_LT(town_groups.size(), town) << "first and last crop of a TownCentre track share the person";
}

// A scratch data/ directory with a PETA label file and a few crops.
struct ScratchData {
  std::string root;
  ScratchData() {
    char tmpl[] = "/tmp/ubd_peta_XXXXXX";
    root = mkdtemp(tmpl);
    mkdir((root + "/pose").c_str(), 0755);
    mkdir((root + "/peta").c_str(), 0755);
    mkdir((root + "/peta/TownCentre").c_str(), 0755);
    cv::imwrite(root + "/peta/TownCentre/1_10.png", cv::Mat(120, 50, CV_8UC3, cv::Scalar(90, 120, 150)));
    cv::imwrite(root + "/peta/TownCentre/1_90.png", cv::Mat(120, 50, CV_8UC3, cv::Scalar(90, 120, 150)));
    cv::imwrite(root + "/peta/TownCentre/2_5.png", cv::Mat(16, 8, CV_8UC3, cv::Scalar(1, 2, 3)));
  }
  ~ScratchData() { std::system(("rm -rf " + root).c_str()); }
  void labels(const std::string& rows) const { std::ofstream(root + "/pose/peta_pose.csv") << "file,label\n" << rows; }
};

TEST(PetaReader, BadRowsAreErrorsNamingTheRowAndAddNothing) {
  ScratchData d;
  std::vector<PoseSample> out;
  std::string error;
  d.labels("TownCentre/1_10.png,S\nTownCentre/1_90.png,NE\n");
  ASSERT_TRUE(read_peta_pose(d.root, 5, &out, &error)) << error;
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].group, out[1].group);
  EXPECT_EQ(out[0].group, 5);
  struct Case {
    const char* rows;
    const char* message;
  };
  const Case cases[] = {
      {"TownCentre/1_10.png,S\nTownCentre/9_9.png,N\n", "peta_pose.csv:3: crop"},
      {"TownCentre/1_10.png,S\nTownCentre/1_90.png,SSW\n", "peta_pose.csv:3: unknown class 'SSW'"},
      {"TownCentre/2_5.png,S\n", "peta_pose.csv:2: crop TownCentre/2_5.png (8x16)"},
      {"Elsewhere/1_10.png,S\n", "peta_pose.csv:2: 'Elsewhere/1_10.png' is in none of the sets"},
  };
  for (const Case& c : cases) {
    d.labels(c.rows);
    std::vector<PoseSample> none;
    error.clear();
    EXPECT_FALSE(read_peta_pose(d.root, 0, &none, &error)) << c.rows;
    EXPECT_NE(error.find(c.message), std::string::npos) << error;
    EXPECT_TRUE(none.empty()) << "nothing is added when a row is bad";
  }
}

}  // namespace
}  // namespace ubd::pose
