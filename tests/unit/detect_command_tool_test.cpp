// `ubd detect` end to end, through the built executable (build/<preset>/bin/ubd next to build/<preset>/tests/):
// an image, a directory with an undecodable file, a video written here with OpenCV, JSON
// records, annotated outputs, and clear errors for a missing input and a bad blob; `ubd
// classify`'s CSV checks and JSON records.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "tests/support/built_commands.h"
#include "tests/support/test_data.h"
#include "tests/support/temp_path.h"

namespace {

using ubd::test::count_of;
using ubd::test::file_exists;
using ubd::test::slurp;

// Runs a command line; returns its exit status and its stderr in `err`.
int run(const std::string& cmd, std::string* err) {
  return ubd::test::run_shell(cmd, ubd::test::temp_path("detect"), nullptr, err);
}

class DetectCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    ubd_ = ubd::test::built_bin_dir() + "/ubd";
    if (!file_exists(ubd_)) GTEST_SKIP() << "ubd executable not built at " << ubd_;
    dir_ = ubd::test::temp_path("detect_cmd");
    std::system(("rm -rf " + dir_ + " && mkdir -p " + dir_ + "/images").c_str());
    ubd::test::RgbImage img;
    ASSERT_TRUE(ubd::test::read_ppm(ubd::test::data_path("golden/test640x480.ppm"), &img));
    cv::Mat rgb(img.height, img.width, CV_8UC3, img.pixels.data()), bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    frame_ = bgr;
    ASSERT_TRUE(cv::imwrite(dir_ + "/images/a.png", bgr));
    ASSERT_TRUE(cv::imwrite(dir_ + "/images/b.png", bgr(cv::Rect(0, 0, 320, 400)).clone()));
    std::ofstream(dir_ + "/images/broken.jpg") << "not a jpeg";
  }
  std::string ubd_, dir_;
  cv::Mat frame_;
};

TEST_F(DetectCommand, DefaultModelIsTheBundleAndGivesUpperBodySquares) {
  std::string err;
  const std::string json = dir_ + "/default.json";
  ASSERT_EQ(run(ubd_ + " detect --no-pose --json " + json + " " + dir_ + "/images/a.png", &err), 0) << err;
  const std::string text = slurp(json);
  // Bundle output: every detection names its member; full-body members add their own box.
  const std::size_t members = count_of(text, "\"member\"");
  EXPECT_GT(members, 0u) << text;
  EXPECT_EQ(members, count_of(text, "\"score\"")) << text;
  EXPECT_GT(count_of(text, "\"full_body\""), 0u) << text;
  // The box (the fields just before each "score") is the upper-body square: w and h print the same.
  for (std::size_t at = text.find("\"score\""); at != std::string::npos; at = text.find("\"score\"", at + 1)) {
    const std::size_t w_at = text.rfind("\"w\": ", at), h_at = text.rfind("\"h\": ", at);
    ASSERT_LT(w_at, h_at) << text;
    const std::string w = text.substr(w_at + 5, text.find(',', w_at) - w_at - 5);
    const std::string h = text.substr(h_at + 5, text.find(',', h_at) - h_at - 5);
    EXPECT_EQ(w, h) << text;
  }
}

TEST_F(DetectCommand, MinScoreLeavesOutTheWeakerDetections) {
  std::string err;
  const std::string all = dir_ + "/all.json", strong = dir_ + "/strong.json", none = dir_ + "/none.json";
  const std::string image = dir_ + "/images/a.png";
  ASSERT_EQ(run(ubd_ + " detect --no-pose --json " + all + " " + image, &err), 0) << err;
  ASSERT_EQ(run(ubd_ + " detect --no-pose --min-score 14 --json " + strong + " " + image, &err), 0) << err;
  ASSERT_EQ(run(ubd_ + " detect --no-pose --min-score 1e9 --json " + none + " " + image, &err), 0) << err;
  const std::string a = slurp(all), s = slurp(strong);
  EXPECT_EQ(count_of(slurp(none), "\"score\""), 0);
  // Every score of the filtered run is >= 14, and they are exactly the unfiltered run's scores >= 14.
  int strong_in_all = 0;
  for (std::size_t at = a.find("\"score\": "); at != std::string::npos; at = a.find("\"score\": ", at + 1))
    strong_in_all += std::strtod(a.c_str() + at + 9, nullptr) >= 14.0;
  for (std::size_t at = s.find("\"score\": "); at != std::string::npos; at = s.find("\"score\": ", at + 1))
    EXPECT_GE(std::strtod(s.c_str() + at + 9, nullptr), 14.0) << s;
  EXPECT_EQ(count_of(s, "\"score\""), strong_in_all);
  EXPECT_LT(strong_in_all, count_of(a, "\"score\"")) << "the test image should hold weak boxes too";
  // The whole value: a leading space or trailing text is a mistake, not the number it starts with.
  for (const char* bad : {"nan", "' 14'", "14x", "''", "1e999"}) {
    EXPECT_EQ(run(ubd_ + " detect --min-score " + bad + " " + image, &err), 2) << bad;
    EXPECT_NE(err.find("--min-score needs a number"), std::string::npos) << err;
  }
}

// The JSON without its timings ("ms" fields), which differ from run to run.
std::string without_timings(const std::string& json) {
  return std::regex_replace(json, std::regex("\"(pose_)?ms\": [-0-9.eE+]+"), "\"ms\": _");
}

TEST_F(DetectCommand, TwoThreadsGiveTheJsonOfOne) {
  const std::string images = dir_ + "/images/a.png " + dir_ + "/images/b.png";
  const std::string acf = ubd::test::data_path("../models/shipped/acfinria.ubm");
  for (const std::string& model : {std::string(), " --model " + acf}) {
    std::string err;
    const std::string one = dir_ + "/threads1.json", two = dir_ + "/threads2.json";
    ASSERT_EQ(run(ubd_ + " detect" + model + " --threads 1 --json " + one + " " + images, &err), 0) << err;
    ASSERT_EQ(run(ubd_ + " detect" + model + " --threads 2 --json " + two + " " + images, &err), 0) << err;
    const std::string a = without_timings(slurp(one)), b = without_timings(slurp(two));
    EXPECT_GT(count_of(a, "\"score\""), 0) << a;
    EXPECT_EQ(a, b) << model;
  }
  std::string err;
  EXPECT_EQ(run(ubd_ + " detect --threads 0 " + images, &err), 2);
  EXPECT_NE(err.find("--threads"), std::string::npos) << err;
  EXPECT_EQ(run(ubd_ + " detect --threads 65 " + images, &err), 2);
  EXPECT_EQ(run(ubd_ + " detect --threads 2x " + images, &err), 2);
  EXPECT_EQ(run(ubd_ + " detect --threads ' 2' " + images, &err), 2);
  EXPECT_EQ(run(ubd_ + " detect --threads 99999999999999999999 " + images, &err), 2);
}

TEST_F(DetectCommand, ImageWithAcfInriaWritesJsonAndAnnotatedImage) {
  std::string err;
  const std::string json = dir_ + "/one.json";
  const std::string acf = ubd::test::data_path("../models/shipped/acfinria.ubm");
  ASSERT_EQ(
      run(ubd_ + " detect --model " + acf + " --json " + json + " --out " + dir_ + "/out " + dir_ + "/images/a.png",
          &err),
      0)
      << err;
  const std::string text = slurp(json);
  EXPECT_EQ(text.front(), '[');
  EXPECT_NE(text.find("\"image\": \"" + dir_ + "/images/a.png\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"width\": 640, \"height\": 480, \"ms\": "), std::string::npos) << text;
  EXPECT_EQ(count_of(text, "\"score\""), 4) << text;                // the four golden detections
  EXPECT_NE(text.find("\"x\": 577.7"), std::string::npos) << text;  // toolbox: 577.777778
  EXPECT_TRUE(file_exists(dir_ + "/out/a.png"));
}

TEST_F(DetectCommand, DirectoryGoesOnPastAnUndecodableFileAndFails) {
  std::string err;
  const std::string json = dir_ + "/dir.json";
  EXPECT_EQ(run(ubd_ + " detect --isa scalar --json " + json + " " + dir_ + "/images", &err), 1);
  EXPECT_NE(err.find("cannot decode image " + dir_ + "/images/broken.jpg"), std::string::npos) << err;
  const std::string text = slurp(json);
  EXPECT_EQ(count_of(text, "\"width\""), 2) << text;  // the two good images
  EXPECT_EQ(count_of(text, "\"error\""), 1) << text;  // and a record for the broken one
  EXPECT_NE(text.find("\"width\": 320, \"height\": 400"), std::string::npos);
}

TEST_F(DetectCommand, VideoFramesAreNamedByIndex) {
  const std::string video = dir_ + "/clip.avi";
  {
    cv::VideoWriter w(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, frame_.size());
    ASSERT_TRUE(w.isOpened());
    for (int i = 0; i < 3; ++i) w.write(frame_);
  }
  std::string err;
  const std::string json = dir_ + "/video.json";
  ASSERT_EQ(run(ubd_ + " detect --every-frame --json " + json + " --out " + dir_ + "/vout " + video, &err), 0) << err;
  const std::string text = slurp(json);
  for (const char* idx : {"\"image\": 0,", "\"image\": 1,", "\"image\": 2,"})
    EXPECT_NE(text.find(idx), std::string::npos) << text;
  EXPECT_TRUE(file_exists(dir_ + "/vout/clip.avi"));
  ASSERT_EQ(run(ubd_ + " detect --every-frame --max-frames 2 --json " + json + " " + video, &err), 0) << err;
  EXPECT_EQ(count_of(slurp(json), "\"image\""), 2);
  // The whole value, not as much of it as reads: "2x" is not 2, an overflow is not "no limit".
  for (const char* bad : {"2x", "0", "-1", "", "99999999999999999999", " 2"}) {
    EXPECT_EQ(run(ubd_ + " detect --max-frames '" + bad + "' " + video, &err), 2) << bad;
    EXPECT_NE(err.find(std::string("--max-frames needs a positive integer, got '") + bad + "'"), std::string::npos)
        << err;
  }
}

TEST_F(DetectCommand, VideoRunsInRealTimeDroppingFramesUnlessEveryFrameIsAsked) {
  // 500 frames per second: 2 ms per frame, less than the default detector needs for a
  // 640x480 frame, so a real-time run has to drop frames; --every-frame keeps them all.
  const std::string video = dir_ + "/fast.avi";
  constexpr int kFrames = 120;
  {
    cv::VideoWriter w(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 500, frame_.size());
    ASSERT_TRUE(w.isOpened());
    for (int i = 0; i < kFrames; ++i) w.write(frame_);
  }
  std::string err;
  const std::string live = dir_ + "/live.json", all = dir_ + "/all.json";
  ASSERT_EQ(run(ubd_ + " detect --no-pose --isa scalar --json " + live + " " + video, &err), 0) << err;
  EXPECT_NE(err.find("dropped to keep up"), std::string::npos) << err;
  const int kept = count_of(slurp(live), "\"image\"");
  EXPECT_GT(kept, 0);
  EXPECT_LT(kept, kFrames) << err;
  // The records keep the frames' own indices: the first frame is always processed.
  EXPECT_NE(slurp(live).find("\"image\": 0,"), std::string::npos);
  ASSERT_EQ(run(ubd_ + " detect --no-pose --isa scalar --every-frame --json " + all + " " + video, &err), 0) << err;
  EXPECT_EQ(count_of(slurp(all), "\"image\""), kFrames);
  EXPECT_EQ(err.find("dropped"), std::string::npos) << err;
  EXPECT_NE(err.find("120 frames in"), std::string::npos) << err;
}

TEST_F(DetectCommand, ClearErrorsForMissingInputBadBlobAndBadIsa) {
  std::string err;
  EXPECT_EQ(run(ubd_ + " detect " + dir_ + "/nothing_here.png", &err), 1);
  EXPECT_NE(err.find("no such file, directory or camera:N"), std::string::npos) << err;
  const std::string bad = dir_ + "/bad.ubm";
  std::ofstream(bad) << "UBDBLOB but not really a blob, long enough to pass the header size check...";
  // A model that cannot be used: nothing could run (2); a missing input: that input failed (1).
  EXPECT_EQ(run(ubd_ + " detect --model " + bad + " " + dir_ + "/images/a.png", &err), 2);
  EXPECT_NE(err.find("bad model blob"), std::string::npos) << err;
  EXPECT_EQ(run(ubd_ + " detect --model " + dir_ + "/missing.ubm " + dir_ + "/images/a.png", &err), 2);
  EXPECT_NE(err.find("cannot read model"), std::string::npos) << err;
  EXPECT_EQ(run(ubd_ + " detect --isa mmx " + dir_ + "/images/a.png", &err), 2);
  EXPECT_NE(err.find("unknown ISA"), std::string::npos) << err;
}

TEST_F(DetectCommand, FrameSmallerThanTheModelGetsAnEmptyRecord) {
  // 40x60 is below the model's size: no window fits, which is no detection, not a failure.
  const std::string small_dir = dir_ + "/small";
  std::system(("mkdir -p " + small_dir).c_str());
  ASSERT_TRUE(cv::imwrite(small_dir + "/tiny.png", frame_(cv::Rect(0, 0, 40, 60)).clone()));
  std::string err;
  const std::string json = dir_ + "/small.json";
  EXPECT_EQ(run(ubd_ + " detect --json " + json + " " + small_dir + "/tiny.png", &err), 0) << err;
  const std::string text = slurp(json);
  EXPECT_NE(text.find("\"width\": 40, \"height\": 60, \"ms\": "), std::string::npos) << text;
  EXPECT_NE(text.find("\"detections\": []}"), std::string::npos) << text;
}

TEST_F(DetectCommand, WideThenTallFramesAreBothDetected) {
  // 4100x1000 then 1000x4100: sized for both at once the detector would need 4100x4100,
  // beyond the 2^24-pixel limit; the second frame is sized for alone instead.
  const std::string shapes = dir_ + "/shapes";
  std::system(("mkdir -p " + shapes).c_str());
  cv::Mat wide, tall;
  cv::resize(frame_, wide, cv::Size(4100, 1000));
  cv::resize(frame_, tall, cv::Size(1000, 4100));
  ASSERT_TRUE(cv::imwrite(shapes + "/1_wide.png", wide));
  ASSERT_TRUE(cv::imwrite(shapes + "/2_tall.png", tall));
  std::string err;
  const std::string json = dir_ + "/shapes.json";
  EXPECT_EQ(run(ubd_ + " detect --json " + json + " " + shapes, &err), 0) << err;
  const std::string text = slurp(json);
  EXPECT_NE(text.find("\"width\": 4100, \"height\": 1000"), std::string::npos) << text;
  EXPECT_NE(text.find("\"width\": 1000, \"height\": 4100"), std::string::npos) << text;
}

// `ubd classify` through the same executable and images.
class ClassifyCommand : public DetectCommand {};

TEST_F(ClassifyCommand, NonFiniteBoxValuesAreRejectedPerRow) {
  // strtof accepts nan and inf; JSON cannot hold them.
  for (const char* value : {"nan", "inf", "-INF"}) {
    const std::string csv = dir_ + "/nonfinite.csv";
    std::ofstream(csv) << "image,x,y,w,h\nimages/a.png,100,50,80,80\nimages/a.png,100," << value << ",80,80\n";
    std::string err;
    // A malformed CSV is refused as a whole: nothing could run.
    EXPECT_EQ(run(ubd_ + " classify --boxes " + csv + " --json " + dir_ + "/nonfinite.json", &err), 2) << value;
    EXPECT_NE(err.find("nonfinite.csv:3: box value '" + std::string(value) + "' is not a finite number"),
              std::string::npos)
        << err;
  }
}

TEST_F(ClassifyCommand, LongImagePathsGiveCompleteRecords) {
  // A path longer than the 512-byte buffer the record used to be formatted in.
  std::string deep = dir_ + "/images";
  for (int i = 0; i < 3; ++i) deep += "/" + std::string(200, static_cast<char>('p' + i));
  std::system(("mkdir -p " + deep).c_str());
  const std::string image = deep + "/a.png";
  ASSERT_GT(image.size(), 600u);
  ASSERT_TRUE(cv::imwrite(image, frame_));
  const std::string csv = dir_ + "/long.csv", json = dir_ + "/long.json";
  std::ofstream(csv) << "image,x,y,w,h\n" << image << ",100,50,80,80\n";
  std::string err;
  ASSERT_EQ(run(ubd_ + " classify --boxes " + csv + " --json " + json, &err), 0) << err;
  const std::string text = slurp(json);
  EXPECT_NE(
      text.find("{\"image\": \"" + image + "\", \"x\": 100.00, \"y\": 50.00, \"w\": 80.00, \"h\": 80.00, \"label\": "),
      std::string::npos)
      << text;
  EXPECT_EQ(count_of(text, "\"scores\""), 1) << text;
}

}  // namespace
