// Street negatives (--street-neg): windows are taken only clear of the dilated person mask,
// and bad street folders are refused with a message naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "models/trainer/street_negatives.h"
#include "models/trainer/trainer.h"
#include "models/trainer/training_windows.h"
#include "tests/support/trainer_inputs.h"
#include "tests/support/temp_path.h"

namespace ubd::train {
namespace {
namespace fs = std::filesystem;

cv::Mat texture(int w, int h, int seed) {
  cv::Mat img(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.at<cv::Vec3b>(y, x) = cv::Vec3b((x * 7 + seed) % 256, (y * 5) % 256, (x * y) % 256);
  return img;
}

// DIR/frames/f<i>.jpg and DIR/person_masks/f<i>.png, a person blob at x 150..170, y 60..140.
std::string make_street(const std::string& name, int count) {
  const fs::path dir = fs::path(test::temp_path("street_" + name));
  fs::remove_all(dir);
  fs::create_directories(dir / "frames");
  fs::create_directories(dir / "person_masks");
  for (int i = 0; i < count; ++i) {
    const std::string stem = "f" + std::to_string(i);
    cv::imwrite((dir / "frames" / (stem + ".jpg")).string(), texture(320, 240, i));
    cv::Mat mask(240, 320, CV_8UC1, cv::Scalar(0));
    cv::rectangle(mask, cv::Rect(150, 60, 20, 80), cv::Scalar(255), cv::FILLED);
    cv::imwrite((dir / "person_masks" / (stem + ".png")).string(), mask);
  }
  return dir.string();
}

std::string make_folder(const std::string& name, int count, int w, int h) {
  return test::image_folder("ubd_street_imgs_" + name, count, w, h, texture);
}

TEST(StreetMasks, MarginExcludesWindowsNearAPerson) {
  const std::string dir = make_street("margin", 1);
  StreetMasks masks;
  std::vector<std::string> frames;
  std::string err;
  ASSERT_TRUE(masks.load(dir, 0, 8, &frames, &err)) << err;
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_FALSE(masks.clear(0, Box{140.f, 50.f, 64.f, 64.f}));   // over the person
  EXPECT_FALSE(masks.clear(0, Box{80.f, 60.f, 66.f, 64.f}));    // ends 4 px left of it: within the margin
  EXPECT_TRUE(masks.clear(0, Box{60.f, 60.f, 64.f, 64.f}));     // ends 26 px left of it
  EXPECT_TRUE(masks.clear(0, Box{150.f, 160.f, 20.f, 40.f}));   // 20 px below it
  EXPECT_FALSE(masks.clear(0, Box{150.f, 146.f, 20.f, 40.f}));  // 6 px below it
  // Without a margin the window 4 px away is clear.
  ASSERT_TRUE(masks.load(dir, 0, 0, &frames, &err)) << err;
  EXPECT_TRUE(masks.clear(0, Box{80.f, 60.f, 64.f, 64.f}));
}

TEST(StreetMasks, RandomWindowsStayClearOfTheDilatedMask) {
  const std::string dir = make_street("random", 2);
  StreetMasks masks;
  std::vector<std::string> frames;
  std::string err;
  ASSERT_TRUE(masks.load(dir, 0, 8, &frames, &err)) << err;
  const WindowGeometry g;
  std::vector<WindowJob> jobs;
  const WindowFilter clear = [&](std::size_t i, const Box& b) { return masks.clear(i, b); };
  ASSERT_TRUE(random_negative_jobs(frames, 0, 200, 1, g, &jobs, &err, clear)) << err;
  EXPECT_GT(jobs.size(), 150u);
  const Box person{150.f - 8.f, 60.f - 8.f, 20.f + 16.f, 80.f + 16.f};
  for (const WindowJob& j : jobs) {
    const Box pw = padded_window(j.object, g);
    const bool overlaps = pw.x < person.x + person.w && person.x < pw.x + pw.w && pw.y < person.y + person.h &&
                          person.y < pw.y + pw.h;
    EXPECT_FALSE(overlaps) << pw.x << "," << pw.y << " " << pw.w;
  }
}

TEST(StreetMasks, RefusesBadFolders) {
  StreetMasks masks;
  std::vector<std::string> frames;
  std::string err;
  // A frame without its mask.
  std::string dir = make_street("nomask", 2);
  fs::remove(fs::path(dir) / "person_masks" / "f1.png");
  EXPECT_FALSE(masks.load(dir, 0, 8, &frames, &err));
  EXPECT_NE(err.find("frames/f1.jpg has no person mask"), std::string::npos) << err;
  // A mask of another size.
  dir = make_street("size", 2);
  cv::imwrite((fs::path(dir) / "person_masks" / "f0.png").string(), cv::Mat(120, 160, CV_8UC1, cv::Scalar(0)));
  EXPECT_FALSE(masks.load(dir, 0, 8, &frames, &err));
  EXPECT_NE(err.find("person_masks/f0.png is 160x120 but its frame"), std::string::npos) << err;
  // An unreadable mask.
  dir = make_street("broken", 1);
  std::ofstream((fs::path(dir) / "person_masks" / "f0.png").string()) << "not a png";
  EXPECT_FALSE(masks.load(dir, 0, 8, &frames, &err));
  EXPECT_NE(err.find("cannot read person mask"), std::string::npos) << err;
  EXPECT_NE(err.find("f0.png"), std::string::npos) << err;
  // An empty frame folder, and no folder.
  dir = make_street("empty", 0);
  EXPECT_FALSE(masks.load(dir, 0, 8, &frames, &err));
  EXPECT_NE(err.find("frames holds no images"), std::string::npos) << err;
  EXPECT_FALSE(masks.load("/nonexistent/street", 0, 8, &frames, &err));
  EXPECT_NE(err.find("/nonexistent/street/frames does not exist"), std::string::npos) << err;
}

TrainerConfig config(const std::string& pos, const std::string& neg) {
  TrainerConfig c = test::small_trainer_config(pos, neg);
  c.street_initial_negatives = 10;
  return c;
}
using test::train_error;

TEST(StreetTraining, TrainerNamesTheBadFile) {
  const std::string pos = make_folder("pos", 2, 96, 160);
  const std::string neg = make_folder("neg", 2, 200, 150);
  std::string dir = make_street("train_nomask", 2);
  fs::remove(fs::path(dir) / "person_masks" / "f0.png");
  TrainerConfig c = config(pos, neg);
  c.street_negatives_dir = dir;
  std::string err = train_error(c);
  EXPECT_NE(err.find("f0.jpg has no person mask"), std::string::npos) << err;
  // An empty negative folder.
  c = config(pos, make_folder("neg_empty", 0, 1, 1));
  err = train_error(c);
  EXPECT_NE(err.find("holds no images"), std::string::npos) << err;
  // A positive crop smaller than the window, among good ones.
  const std::string mixed = make_folder("pos_mixed", 2, 96, 160);
  cv::imwrite(mixed + "/zz_small.png", texture(40, 60, 0));
  err = train_error(config(mixed, neg));
  EXPECT_NE(err.find("positive crop " + mixed + "/zz_small.png (40x60) cannot hold"), std::string::npos) << err;
  // The same for the full-body window, which is larger.
  c = config(pos, neg);
  c.shape = WindowShape::kFullBody;
  c.geometry = window_geometry(c.shape);
  const std::string inria_sized = make_folder("pos_fb_small", 2, 48, 96);
  c.positives_dir = inria_sized;
  err = train_error(c);
  EXPECT_NE(err.find("cannot hold the 64x128 px padded model window"), std::string::npos) << err;
}

TEST(StreetTraining, StreetWindowsJoinTheNegatives) {
  const std::string pos = make_folder("pos_ok", 4, 96, 160);
  const std::string neg = make_folder("neg_ok", 2, 200, 150);
  TrainerConfig c = config(pos, neg);
  c.street_negatives_dir = make_street("train_ok", 2);
  c.street_initial_negatives = 40;
  c.rounds = {2, 4};
  DetectorModelData model;
  TrainReport report;
  std::string err;
  ASSERT_TRUE(train_detector(c, &model, &report, &err)) << err;
  EXPECT_EQ(report.street_images, 2);
  EXPECT_GT(report.street_negatives, 30);
  EXPECT_EQ(report.random_negatives, 10 + report.street_negatives);
}

}  // namespace
}  // namespace ubd::train
