// The trainer refuses bad input with a message naming the problem: missing folders,
// unreadable images, too few positives, a window larger than the images; its command
// (`ubd-offline train-detector`) refuses an option value with one line naming that option.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "models/trainer/trainer.h"
#include "tests/support/built_commands.h"
#include "tests/support/trainer_inputs.h"
#include "tests/support/temp_path.h"

namespace ubd::train {
namespace {
namespace fs = std::filesystem;

// A fresh folder of `count` w x h grey-gradient PNGs.
std::string make_folder(const std::string& name, int count, int w, int h) {
  return test::image_folder("ubd_trainer_" + name, count, w, h, [](int w, int h, int i) {
    cv::Mat img(h, w, CV_8UC3);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) img.at<cv::Vec3b>(y, x) = cv::Vec3b(x * 3 + i, y * 2, (x + y) % 256);
    return img;
  });
}

TrainerConfig config(const std::string& pos, const std::string& neg) { return test::small_trainer_config(pos, neg); }
using test::train_error;

TEST(TrainerRefuses, MissingFolders) {
  const std::string neg = make_folder("neg_ok", 2, 200, 150);
  EXPECT_NE(train_error(config("/nonexistent/pos", neg)).find("/nonexistent/pos does not exist"), std::string::npos);
  const std::string pos = make_folder("pos_ok", 2, 96, 160);
  EXPECT_NE(train_error(config(pos, "/nonexistent/neg")).find("/nonexistent/neg does not exist"), std::string::npos);
  const std::string empty = make_folder("empty", 0, 1, 1);
  EXPECT_NE(train_error(config(empty, neg)).find("holds no images"), std::string::npos);
}

TEST(TrainerRefuses, UnreadableImage) {
  const std::string pos = make_folder("pos_broken", 2, 96, 160);
  std::ofstream(pos + "/zz_broken.png") << "this is not a PNG";
  const std::string neg = make_folder("neg_ok2", 2, 200, 150);
  const std::string err = train_error(config(pos, neg));
  EXPECT_NE(err.find("cannot read image"), std::string::npos) << err;
  EXPECT_NE(err.find("zz_broken.png"), std::string::npos) << err;
}

TEST(TrainerRefuses, TooFewPositives) {
  const std::string pos = make_folder("pos_few", 3, 96, 160);  // 3 crops x 6 augmentations = 18
  const std::string neg = make_folder("neg_ok3", 2, 200, 150);
  TrainerConfig c = config(pos, neg);
  c.min_positives = 100;
  const std::string err = train_error(c);
  EXPECT_NE(err.find("too few positives: 18 windows from 3 images"), std::string::npos) << err;
}

TEST(TrainerRefuses, WindowLargerThanImages) {
  const std::string neg = make_folder("neg_ok4", 2, 200, 150);
  // 48x80 crops cannot hold the 64 px padded window around a 39 px upper body.
  const std::string small_pos = make_folder("pos_small", 2, 48, 80);
  std::string err = train_error(config(small_pos, neg));
  EXPECT_NE(err.find("cannot hold the 64x64 px padded model window"), std::string::npos) << err;
  // A 128 px window does not fit the 96x160 INRIA crops either.
  const std::string pos = make_folder("pos_ok5", 2, 96, 160);
  TrainerConfig c = config(pos, neg);
  c.geometry.padded_h = c.geometry.padded_w = 128;
  err = train_error(c);
  EXPECT_NE(err.find("cannot hold the 128x128 px padded model window"), std::string::npos) << err;
  // Negative images smaller than the window.
  const std::string tiny_neg = make_folder("neg_tiny", 2, 40, 40);
  err = train_error(config(pos, tiny_neg));
  EXPECT_NE(err.find("smaller than the 64x64 px model window"), std::string::npos) << err;
}

TEST(TrainerRefuses, InconsistentConfig) {
  TrainerConfig c = config("/tmp", "/tmp");
  c.rounds = {};
  EXPECT_NE(train_error(c).find("no boosting rounds"), std::string::npos);
  c.rounds = {8, 4};
  EXPECT_NE(train_error(c).find("non-decreasing"), std::string::npos);
  c.rounds = {4};
  c.geometry.padded_h = c.geometry.padded_w = 30;
  EXPECT_NE(train_error(c).find("padded size"), std::string::npos);
  c.geometry = WindowGeometry{};
  c.rotations_deg = {};
  EXPECT_NE(train_error(c).find("no positive rotations"), std::string::npos);
  c.rotations_deg = {0.0};
  c.tree_depth = kMaxTreeDepth + 1;
  EXPECT_NE(train_error(c).find("tree depth must be 1.."), std::string::npos);
  c.tree_depth = 2;
  c.lower_part_negatives = true;
  c.person_part_negatives = false;
  EXPECT_NE(train_error(c).find("person-part negatives, which are off"), std::string::npos);
  c.lower_part_negatives = false;
  c.edge_cut_part_fraction = 0.3;
  EXPECT_NE(train_error(c).find("edge-cut part negatives are cut copies"), std::string::npos);
  c.edge_cut_part_fraction = 1.5;
  c.person_part_negatives = true;
  EXPECT_NE(train_error(c).find("edge-cut part fraction must be within [0, 1]"), std::string::npos);
  c.edge_cut_part_fraction = 0.0;
  c.lower_part_negatives = true;
  c.shape = WindowShape::kFullBody;
  c.geometry = window_geometry(WindowShape::kFullBody);
  EXPECT_NE(train_error(c).find("upperbody and halfbody shapes only"), std::string::npos);
  c.lower_part_negatives = false;
  c.frame_cut_part_mining = true;
  EXPECT_NE(train_error(c).find("frame-cut part mining cuts people below the waist: upperbody and halfbody"),
            std::string::npos);
  c.shape = WindowShape::kHalfBody;
  c.geometry = window_geometry(WindowShape::kHalfBody);
  c.parts_per_crop = 0;
  EXPECT_NE(train_error(c).find("frame-cut part mining needs person-part mining"), std::string::npos);
  c.parts_per_crop = 3;
  c.frame_cut_part_max_iou = 0.7;
  EXPECT_NE(train_error(c).find("frame-cut part mining's IoU bound must be within (0, 0.5]"), std::string::npos);
}

struct CommandResult {
  int status = -1;
  std::string err;
};

// `ubd-offline train-detector` with folders that do not exist: a run that got past the options
// would fail in the trainer instead (status 1).
CommandResult train_command(const std::string& options) {
  const std::string cmd = test::built_bin_dir() + "/ubd-offline train-detector --pos /nonexistent/pos --neg " +
                          "/nonexistent/neg --out " + test::temp_path("never.ubm") + " " + options;
  CommandResult r;
  r.status = test::run_shell(cmd, test::temp_path("train_command"), nullptr, &r.err);
  return r;
}

TEST(TrainerCommandRefuses, NegativeUpscalesOutsideOneToFourByName) {
  if (!test::file_exists(test::built_bin_dir() + "/ubd-offline")) GTEST_SKIP() << "ubd-offline not built";
  for (const char* bad : {"0.5", "5", "50", "1,,2", "1,", "2x"}) {
    SCOPED_TRACE(bad);
    const CommandResult r = train_command(std::string("--neg-upscales '") + bad + "'");
    EXPECT_EQ(r.status, 2) << r.err;
    const std::string expected = "train-detector: --neg-upscales expects a comma list of factors within [1, 4], got '";
    EXPECT_EQ(r.err, expected + bad + "'\n");
  }
}

TEST(TrainerCommandRefuses, RotationsOutsidePlusMinus45AndBadLists) {
  if (!test::file_exists(test::built_bin_dir() + "/ubd-offline")) GTEST_SKIP() << "ubd-offline not built";
  for (const char* bad : {"46", "-3,0,", "3;0"}) {
    SCOPED_TRACE(bad);
    const CommandResult r = train_command(std::string("--rotations '") + bad + "'");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(test::count_of(r.err, "\n"), 1) << r.err;
    EXPECT_NE(r.err.find("--rotations expects"), std::string::npos) << r.err;
  }
  const CommandResult r = train_command("--rounds 32,128,");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--rounds expects"), std::string::npos) << r.err;
}

TEST(TrainerCommandRefuses, TreeDepthOutsideOneToFour) {
  if (!test::file_exists(test::built_bin_dir() + "/ubd-offline")) GTEST_SKIP() << "ubd-offline not built";
  for (const char* bad : {"0", "5", "2x", "", " 3"}) {
    SCOPED_TRACE(bad);
    const CommandResult r = train_command(std::string("--tree-depth '") + bad + "'");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err, std::string("train-detector: --tree-depth expects 1..4, got '") + bad + "'\n");
  }
}

TEST(TrainerCommandRefuses, FrameCutIouOutsideZeroToHalf) {
  if (!test::file_exists(test::built_bin_dir() + "/ubd-offline")) GTEST_SKIP() << "ubd-offline not built";
  for (const char* bad : {"0", "0.6", "0.3x", "-0.1"}) {
    SCOPED_TRACE(bad);
    const CommandResult r = train_command(std::string("--frame-cut-mining --frame-cut-max-iou '") + bad + "'");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err,
              std::string("train-detector: --frame-cut-max-iou expects an IoU in (0, 0.5], got '") + bad + "'\n");
  }
}

// The named choices: a value that is none of them gets one line that lists them, status 2.
TEST(TrainerCommandRefuses, UnknownBoostShapeAndCascadeListingTheChoices) {
  if (!test::file_exists(test::built_bin_dir() + "/ubd-offline")) GTEST_SKIP() << "ubd-offline not built";
  const char* const cases[][2] = {
      {"--boost gentle", "train-detector: --boost is discrete or real\n"},
      {"--shape head", "train-detector: --shape is upperbody, halfbody or fullbody\n"},
      {"--cascade loose", "train-detector: --cascade is toolbox or tight\n"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c[0]);
    const CommandResult r = train_command(c[0]);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err, c[1]);
  }
}

}  // namespace
}  // namespace ubd::train
