// Positives from crops with explicit person boxes (models/trainer/positive_boxes.h): the
// object box derived from the person box, the border replication where the window runs past a
// tight crop, the refusals of every bad input naming the CSV line, the person-part filter, and
// a tiny training on the shipped VIPeR boxes that gives the same bytes for any thread count, and
// crops that give only person-part negatives (--part-boxes).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "models/format/detector_blob.h"
#include "models/trainer/positive_boxes.h"
#include "models/trainer/trainer.h"
#include "models/trainer/window_crop.h"
#include "models/trainer/window_jobs.h"
#include "tests/support/test_data.h"
#include "tests/support/trainer_inputs.h"

namespace ubd::train {
namespace {

// Person height whose upper-body square is exactly the 40 px object: the crop is cut pixel for pixel.
constexpr float kNativeHeight = 40.0f / 0.41f;

std::string temp_dir() {
  static std::string dir;
  if (dir.empty()) {
    char tmpl[] = "/tmp/ubd_pos_boxes_XXXXXX";
    dir = mkdtemp(tmpl);
  }
  return dir;
}

std::string write_crop(const std::string& name, int w, int h, std::uint64_t seed) {
  const std::string path = temp_dir() + "/" + name;
  EXPECT_TRUE(cv::imwrite(path, test::noise_image(w, h, seed)));
  return path;
}

std::string write_csv(const std::string& name, const std::string& text) {
  const std::string path = temp_dir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

bool read(const std::string& csv, std::vector<PositiveBox>* boxes, std::string* err, int max_boxes = 0) {
  boxes->clear();
  return read_positive_boxes({csv}, temp_dir(), max_boxes, "--pos-boxes", boxes, err);
}

TEST(PositiveBoxes, ObjectBoxesFollowThePersonBox) {
  const Box person{10.f, 5.f, 20.f, 100.f};
  const Box ub = upper_body_of_person(person);
  EXPECT_NEAR(ub.w, 41.0, 1e-4);
  EXPECT_EQ(ub.w, ub.h);
  EXPECT_NEAR(ub.x + 0.5 * ub.w, 20.0, 1e-4);  // centred on the person box
  EXPECT_FLOAT_EQ(ub.y, 5.f);                  // top at the head top
  const WindowGeometry fg = window_geometry(WindowShape::kFullBody);
  const Box fb = object_box_of_person(WindowShape::kFullBody, fg, person);
  EXPECT_NEAR(fb.h, 100 / kFullBodyPersonPerObject, 1e-3);
  EXPECT_NEAR(fb.y, 5 - kFullBodyHeadTopInObject * fb.h, 1e-3);
  EXPECT_NEAR(fb.x + 0.5 * fb.w, 20.0, 1e-4);
  const WindowGeometry hg = window_geometry(WindowShape::kHalfBody);
  const Box hb = object_box_of_person(WindowShape::kHalfBody, hg, person);
  EXPECT_NEAR(hb.h, 50.0, 1e-3);
  EXPECT_FLOAT_EQ(hb.y, 5.f);
  // The INRIA crops' person box gives the INRIA object boxes, for every shape.
  for (WindowShape s : {WindowShape::kUpperBody, WindowShape::kHalfBody, WindowShape::kFullBody}) {
    const WindowGeometry g = window_geometry(s);
    const Box a = object_box(s, g, 96, 160), b = object_box_of_person(s, g, inria_person(96, 160));
    EXPECT_NEAR(a.x, b.x, 1e-4);
    EXPECT_NEAR(a.y, b.y, 1e-4);
    EXPECT_NEAR(a.w, b.w, 1e-4);
    EXPECT_NEAR(a.h, b.h, 1e-4);
  }
}

TEST(PositiveBoxes, ReadsLinesSkipsHeaderAndCommentsAndStopsAtMax) {
  write_crop("a.png", 48, 128, 1);
  write_crop("b.png", 60, 140, 2);
  const std::string csv = write_csv("ok.csv",
                                    "file,x,y,w,h\n# comment\n\na.png,4,3,40,123\nb.png, 10.5 ,2,30,130\r\n"
                                    "a.png,0,0,48,128\n");
  std::vector<PositiveBox> boxes;
  std::string err;
  ASSERT_TRUE(read(csv, &boxes, &err)) << err;
  ASSERT_EQ(boxes.size(), 3u);
  EXPECT_EQ(boxes[0].path, temp_dir() + "/a.png");
  EXPECT_EQ(boxes[0].width, 48);
  EXPECT_EQ(boxes[1].height, 140);
  EXPECT_FLOAT_EQ(boxes[1].person.x, 10.5f);
  ASSERT_TRUE(read(csv, &boxes, &err, 2)) << err;
  EXPECT_EQ(boxes.size(), 2u);
  // Several CSVs are read in order, the limit over all of them.
  boxes.clear();
  ASSERT_TRUE(read_positive_boxes({csv, csv}, temp_dir(), 4, "--pos-boxes", &boxes, &err)) << err;
  EXPECT_EQ(boxes.size(), 4u);
}

TEST(PositiveBoxes, RefusesEveryBadInputNamingTheLine) {
  write_crop("c.png", 48, 128, 3);
  std::vector<PositiveBox> boxes;
  std::string err;
  EXPECT_FALSE(read(temp_dir() + "/absent.csv", &boxes, &err));
  EXPECT_EQ(err.rfind("--pos-boxes: cannot read CSV", 0), 0u) << err;
  EXPECT_NE(err.find("absent.csv"), std::string::npos) << err;
  struct Case {
    const char* line;
    const char* why;
  };
  const Case cases[] = {
      {"missing.png,4,3,40,120", "cannot read image"},
      {"c.png,4,3,40", "expected 5 fields"},
      {"c.png,4,3,40,120,7", "expected 5 fields"},
      {"c.png,4,x3,40,120", "y is not a finite number"},
      {"c.png,4,3,nan,120", "w is not a finite number"},
      {"c.png,4,3,40,inf", "h is not a finite number"},
      {"c.png,4,3,0,120", "at least 1 pixel"},
      {",4,3,40,120", "empty file name"},
      {"c.png,-10,3,40,120", "outside image"},  // 10 px left of the crop > 5% of 120
      {"c.png,4,3,40,140", "outside image"},    // feet 15 px below the crop
      {"c.png,4,-6.5,40,120", "outside image"},
  };
  for (const Case& c : cases) {
    const std::string csv = write_csv("bad.csv", std::string("file,x,y,w,h\nc.png,4,3,40,120\n") + c.line + "\n");
    EXPECT_FALSE(read(csv, &boxes, &err)) << c.line;
    EXPECT_NE(err.find(c.why), std::string::npos) << c.line << ": " << err;
    EXPECT_EQ(err.rfind("--pos-boxes " + csv + ":3: ", 0), 0u) << c.line << ": " << err;
  }
  // Within the 5% overhang: accepted (a head top a few pixels above a tight crop).
  const std::string csv = write_csv("edge.csv", "c.png,-2,-3,52,130\n");
  EXPECT_TRUE(read(csv, &boxes, &err)) << err;
}

TEST(PositiveBoxes, WindowPastATightCropReplicatesTheBorderAndIsPaddedLikeAFrame) {
  const WindowGeometry g = window_geometry(WindowShape::kUpperBody);
  const int w = 40, h = 110;
  const std::string path = write_crop("tight.png", w, h, 4);
  const std::string csv = write_csv("tight.csv",
                                    "tight.png,0,6," + std::to_string(w) + "," + std::to_string(kNativeHeight) + "\n");
  std::vector<PositiveBox> boxes;
  std::string err;
  ASSERT_TRUE(read(csv, &boxes, &err)) << err;
  std::vector<WindowJob> jobs;
  positive_box_jobs(boxes, 5, {-3.0, 0.0, 3.0}, true, WindowShape::kUpperBody, g, &jobs);
  ASSERT_EQ(jobs.size(), 6u);
  for (const WindowJob& j : jobs) EXPECT_EQ(j.image, 5);
  EXPECT_TRUE(jobs[1].mirror);
  EXPECT_EQ(jobs[2].angle_deg, 0.0);
  // The unrotated window at scale 1: the crop's pixels, its outside the nearest border pixel.
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  const cv::Mat crop = cut_window(img, jobs[2].object, g, 0.0, false);
  ASSERT_EQ(crop.cols, g.crop_w());
  const int x0 = (g.crop_w() - w) / 2;  // the crop is centred in the window
  ASSERT_EQ(x0, 20);
  const int y0 = static_cast<int>(std::lround(6 + 20 - 0.5 * g.crop_h()));
  for (int r = 0; r < g.crop_h(); ++r) {
    const int yi = std::min(h - 1, std::max(0, y0 + r));
    for (int c = 0; c < g.crop_w(); ++c) {
      const int xi = std::min(w - 1, std::max(0, c - x0));
      ASSERT_EQ(crop.at<cv::Vec3b>(r, c), img.at<cv::Vec3b>(yi, xi)) << r << "," << c;
    }
  }
  // Features: the cells outside the crop are 0 in every non-colour channel (the pyramid's
  // border padding), the colour channels keep the replicated colour.
  FeatureSetup setup;
  ASSERT_TRUE(variant_channels('c', &setup.channels));
  setup.geometry = g;
  setup.pyramid = detector_pyramid(g);
  std::vector<std::string> images(6, "");
  images[5] = path;
  const std::vector<WindowJob> one{jobs[2]};
  std::vector<float> f;
  ASSERT_TRUE(compute_window_features(images, one, setup, 1, "test", &f, &err)) << err;
  const int cells = g.cells_h() * g.cells_w();
  int outside_zero = 0, outside_colour = 0;
  for (int k = 0; k < setup.channels.channel_count(); ++k)
    for (int r = 0; r < g.cells_h(); ++r)
      for (int c = 0; c < 2; ++c) {  // the two leftmost cells lie wholly left of the crop
        const float v = f[static_cast<std::size_t>(k * cells + r * g.cells_w() + c)];
        if (channel_kind(setup.channels, k) == ChannelKind::kColor) outside_colour += v != 0.f;
        else outside_zero += v == 0.f;
      }
  EXPECT_EQ(outside_zero, (setup.channels.channel_count() - 3) * g.cells_h() * 2);
  EXPECT_GT(outside_colour, 0);
}

TEST(PositiveBoxes, PartNegativesOnlyWhereTheyLieInTheCrop) {
  const WindowGeometry g = window_geometry(WindowShape::kUpperBody);
  write_crop("wide.png", 200, 160, 5);
  write_crop("narrow.png", 48, 128, 6);
  std::vector<PositiveBox> boxes;
  std::string err;
  ASSERT_TRUE(read(write_csv("parts.csv", "wide.png,80,20,40,120\nnarrow.png,4,3,40,123\n"), &boxes, &err)) << err;
  const PartOptions parts{true, true};
  std::vector<WindowJob> wide, narrow;
  positive_box_part_jobs({boxes[0]}, 0, WindowShape::kUpperBody, g, parts, &wide);
  positive_box_part_jobs({boxes[1]}, 0, WindowShape::kUpperBody, g, parts, &narrow);
  // Wide crop: torso, legs, 6 nested/shifted, 3 near-miss. Narrow: the shifted (x2), the
  // enlarged and the raised near-miss squares leave it.
  EXPECT_EQ(wide.size(), 11u);
  EXPECT_EQ(narrow.size(), 7u);
  for (const WindowJob& j : narrow) {
    EXPECT_GE(j.object.x, -0.1 * j.object.w);
    EXPECT_LE(j.object.x + j.object.w, 48 + 0.1 * j.object.w);
  }
}

// A tiny training on the first 24 shipped VIPeR side-view boxes and 10 negative images.
TrainerConfig tiny_viper_training(const std::string& data, const std::string& neg, char variant, int threads,
                                  std::uint64_t seed) {
  TrainerConfig c;
  c.positive_box_csvs = {ubd::test::data_path("../models/trainer/positive_boxes/viper_side.csv")};
  c.positive_box_root = data;
  c.max_positive_boxes = 24;
  c.negatives_dir = neg;
  variant_channels(variant, &c.channels);
  c.max_negative_images = 10;
  c.rounds = {4, 16};
  c.initial_negatives = 300;
  c.negatives_per_image = 10;
  c.threads = threads;
  c.seed = seed;
  return c;
}

TEST(PositiveBoxes, TrainingOnShippedViperBoxesIsDeterministic) {
  const std::string data = ubd::test::shared_path("data");
  const std::string neg = ubd::test::shared_path("data/negatives");
  if (data.empty() || neg.empty()) GTEST_SKIP() << "../shared/data not present";
  auto config = [&](int threads) { return tiny_viper_training(data, neg, 'c', threads, 3); };
  std::vector<std::vector<std::uint8_t>> blobs;
  TrainReport report;
  for (int threads : {2, 1}) {
    DetectorModelData model;
    std::string err;
    ASSERT_TRUE(train_detector(config(threads), &model, &report, &err)) << err;
    blobs.push_back(build_detector_blob(model, &err));
    ASSERT_FALSE(blobs.back().empty()) << err;
  }
  EXPECT_EQ(blobs[0], blobs[1]) << "same seed, different thread count: blobs differ";
  EXPECT_EQ(report.positive_boxes, 24);
  EXPECT_EQ(report.positive_images, 0);
  EXPECT_EQ(report.positives, 24 * 6);
  // Tight 48 px crops: only the parts inside them (torso, legs, four nested squares).
  EXPECT_EQ(report.part_negatives, 24 * 6);
}

TEST(PositiveBoxes, PartBoxCropsGiveOnlyPartNegatives) {
  const std::string data = ubd::test::shared_path("data");
  const std::string neg = ubd::test::shared_path("data/negatives");
  if (data.empty() || neg.empty()) GTEST_SKIP() << "../shared/data not present";
  // The first five TownCentre people of the shipped CSV (persons 137-294 px tall).
  std::ifstream all(ubd::test::data_path("../models/trainer/positive_boxes/TownCentre_all.csv"));
  std::string line, text;
  for (int i = 0; i < 6 && std::getline(all, line); ++i) text += line + "\n";
  const std::string part_csv = write_csv("town5.csv", text);
  std::vector<PositiveBox> part_boxes;
  std::string err;
  ASSERT_TRUE(read_positive_boxes({part_csv}, data, 0, "--part-boxes", &part_boxes, &err)) << err;
  ASSERT_EQ(part_boxes.size(), 5u);
  const WindowGeometry g = window_geometry(WindowShape::kFullBody);
  std::vector<WindowJob> expected_parts;
  positive_box_part_jobs(part_boxes, 0, WindowShape::kFullBody, g, PartOptions{true, false}, &expected_parts);
  ASSERT_GT(expected_parts.size(), 0u);

  auto config = [&](int threads, bool with_parts) {
    TrainerConfig c = tiny_viper_training(data, neg, 'b', threads, 5);
    if (with_parts) c.part_box_csvs = {part_csv};
    c.shape = WindowShape::kFullBody;
    c.geometry = g;
    return c;
  };
  TrainReport plain, with_parts;
  DetectorModelData model;
  ASSERT_TRUE(train_detector(config(1, false), &model, &plain, &err)) << err;
  std::vector<std::vector<std::uint8_t>> blobs;
  for (int threads : {2, 1}) {
    ASSERT_TRUE(train_detector(config(threads, true), &model, &with_parts, &err)) << err;
    blobs.push_back(build_detector_blob(model, &err));
    ASSERT_FALSE(blobs.back().empty()) << err;
  }
  EXPECT_EQ(blobs[0], blobs[1]) << "same seed, different thread count: blobs differ";
  // The positives are the VIPeR boxes alone; the part-box crops add only their parts.
  EXPECT_EQ(with_parts.positives, plain.positives);
  EXPECT_EQ(with_parts.positive_boxes, 24);
  EXPECT_EQ(with_parts.part_box_images, 5);
  EXPECT_EQ(with_parts.part_negatives, plain.part_negatives + static_cast<int>(expected_parts.size()));

  // With both kinds of part negatives off, part-box crops would give nothing: refused.
  TrainerConfig off = config(1, true);
  off.person_part_negatives = false;
  off.parts_per_crop = 0;
  EXPECT_FALSE(train_detector(off, &model, &with_parts, &err));
  EXPECT_NE(err.find("part-box"), std::string::npos) << err;

  // A bad part-box CSV is refused before any training, naming its option and its line.
  const std::string bad_csv = write_csv("town_bad.csv", text + "absent.png,1,2,30,90\n");
  TrainerConfig bad = config(1, true);
  bad.part_box_csvs = {bad_csv};
  EXPECT_FALSE(train_detector(bad, &model, &with_parts, &err));
  EXPECT_EQ(err.rfind("--part-boxes " + bad_csv + ":7: cannot read image", 0), 0u) << err;
}

}  // namespace
}  // namespace ubd::train
