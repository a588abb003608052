// The offline side of detector bundles: the writer (models/format/bundle_blob.h) produces what
// the engine reads, in place, and refuses what it would reject; the FPPI calibration arithmetic;
// `ubd-offline bundle` (members with mappings, labels, --calibrate-neg) and `ubd detect --model BUNDLE
// --json` end to end through the built executable.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/detect/detector.h"
#include "engine/detect/detector_model.h"
#include "models/eval/fppi_calibration.h"
#include "models/format/bundle_blob.h"
#include "tests/support/built_commands.h"
#include "tests/support/test_data.h"
#include "tests/support/temp_path.h"

namespace ubd {
namespace {

std::vector<std::uint8_t> shipped(const char* name) {
  return test::read_bytes(test::data_path(std::string("../models/shipped/") + name));
}

struct Opened {
  std::vector<std::uint64_t> storage;
  DetectorModel model;
  Status open(const std::vector<std::uint8_t>& bytes) {
    storage.assign(bytes.size() / 8 + 1, 0);
    std::memcpy(storage.data(), bytes.data(), bytes.size());
    return model.open(storage.data(), bytes.size());
  }
};

TEST(BundleWriter, WritesWhatTheEngineReadsInPlace) {
  BundleSpec spec;
  BundleMemberSpec ub, acf;
  ub.blob = shipped("ubd_upperbody_b.ubm");
  acf.blob = shipped("acfinria.ubm");
  ASSERT_FALSE(ub.blob.empty());
  ASSERT_FALSE(acf.blob.empty());
  acf.side_per_h = 0.415f, acf.top_per_h = 0.003f, acf.dx_per_w = 0.002f;
  acf.score_scale = 0.25f, acf.score_offset = -1.5f;
  acf.label = "full_body";
  spec.members = {ub, acf};
  std::string error;
  const std::vector<std::uint8_t> bytes = build_bundle_blob(spec, &error);
  ASSERT_FALSE(bytes.empty()) << error;
  Opened o;
  ASSERT_EQ(o.open(bytes), Status::kOk) << o.model.error();
  EXPECT_TRUE(o.model.is_bundle());
  ASSERT_EQ(o.model.member_count(), 2);
  EXPECT_STREQ(o.model.mapping(1).label, "full_body");
  EXPECT_EQ(o.model.mapping(1).side_per_h, 0.415f);
  EXPECT_EQ(o.model.mapping(1).score_offset, -1.5f);
  EXPECT_TRUE(o.model.mapping(0).identity_box());
  EXPECT_EQ(o.model.member(1).tree_count(), 2048);
  // Members sit at 64-byte marks of the bundle (their params section, first in a member, shows it).
  for (int m = 0; m < 2; ++m) {
    const auto* first = reinterpret_cast<const std::uint8_t*>(&o.model.member(m).params());
    const auto offset = static_cast<std::size_t>(first - reinterpret_cast<const std::uint8_t*>(o.storage.data()));
    EXPECT_EQ(offset % 64, 0u) << m;
  }
  // The same detections as the member alone when the bundle holds only it (identity mapping).
  BundleSpec one;
  one.members = {ub};
  Opened single, plain;
  ASSERT_EQ(single.open(build_bundle_blob(one, &error)), Status::kOk) << error;
  ASSERT_EQ(plain.open(ub.blob), Status::kOk);
  test::RgbImage frame;
  ASSERT_TRUE(test::read_ppm(test::data_path("golden/test640x480.ppm"), &frame));
  std::vector<std::uint8_t> a1(Detector::arena_bytes(single.model, 640, 480)),
      a2(Detector::arena_bytes(plain.model, 640, 480));
  Detector d1, d2;
  ASSERT_EQ(d1.init(single.model, 640, 480, a1.data(), a1.size()), Status::kOk);
  ASSERT_EQ(d2.init(plain.model, 640, 480, a2.data(), a2.size()), Status::kOk);
  Detections r1, r2;
  ASSERT_EQ(d1.detect(frame.view(), &r1), Status::kOk);
  ASSERT_EQ(d2.detect(frame.view(), &r2), Status::kOk);
  ASSERT_EQ(r1.count, r2.count);
  for (int i = 0; i < r1.count; ++i) EXPECT_EQ(std::memcmp(&r1.items[i], &r2.items[i], sizeof(Detection)), 0) << i;
}

TEST(BundleWriter, RefusesWhatTheEngineWouldRejectWithItsMessage) {
  std::string error;
  BundleSpec none;
  EXPECT_TRUE(build_bundle_blob(none, &error).empty());
  EXPECT_NE(error.find("0 members"), std::string::npos) << error;
  BundleSpec grey_and_luv;
  BundleMemberSpec a, b;
  a.blob = shipped("ubd_upperbody_a.ubm");
  b.blob = shipped("acfinria.ubm");
  grey_and_luv.members = {a, b};
  EXPECT_TRUE(build_bundle_blob(grey_and_luv, &error).empty());
  EXPECT_NE(error.find("member 1 disagrees with member 0 on color_mode"), std::string::npos) << error;
  BundleSpec nan_scale;
  b.score_scale = std::nanf("");
  a.blob = b.blob;
  nan_scale.members = {a, b};
  EXPECT_TRUE(build_bundle_blob(nan_scale, &error).empty());
  EXPECT_NE(error.find("member 1: score calibration"), std::string::npos) << error;
  BundleSpec long_label;
  a.label = "a_label_of_sixteen";
  long_label.members = {a};
  EXPECT_TRUE(build_bundle_blob(long_label, &error).empty());
  EXPECT_NE(error.find("longer than 15"), std::string::npos) << error;
  BundleSpec bad_label;
  a.label = "Full Body";
  bad_label.members = {a};
  EXPECT_TRUE(build_bundle_blob(bad_label, &error).empty());
  EXPECT_NE(error.find("label"), std::string::npos) << error;
}

TEST(FppiCalibration, ScoreAtFppiIsTheKthHighestScore) {
  const std::vector<float> scores = {5, 1, 9, 3, 7, 2, 8, 4, 6, 0};
  double s = 0;
  std::string error;
  // 10 images: FPPI 0.5 -> 5 detections above the threshold -> the 5th highest, 5.
  ASSERT_TRUE(eval::score_at_fppi(scores, 10, 0.5, &s, &error)) << error;
  EXPECT_EQ(s, 5);
  ASSERT_TRUE(eval::score_at_fppi(scores, 10, 0.1, &s, &error));
  EXPECT_EQ(s, 9);
  ASSERT_TRUE(eval::score_at_fppi(scores, 100, 0.001, &s, &error));  // at least one detection
  EXPECT_EQ(s, 9);
  EXPECT_FALSE(eval::score_at_fppi(scores, 10, 2, &s, &error));  // 20 needed, 10 present
  EXPECT_NE(error.find("never reach FPPI 2"), std::string::npos) << error;
  EXPECT_FALSE(eval::score_at_fppi(scores, 0, 1, &s, &error));
}

TEST(FppiCalibration, AffineMapSendsTheMembersPointsOntoTheReferences) {
  double scale = 0, offset = 0;
  std::string error;
  ASSERT_TRUE(eval::affine_through(1.5, 4.5, 10, 40, &scale, &offset, &error)) << error;
  EXPECT_DOUBLE_EQ(10 * scale + offset, 1.5);
  EXPECT_DOUBLE_EQ(40 * scale + offset, 4.5);
  EXPECT_GT(scale, 0);
  EXPECT_FALSE(eval::affine_through(1.5, 4.5, 10, 10, &scale, &offset, &error));
  EXPECT_FALSE(eval::affine_through(4.5, 1.5, 10, 40, &scale, &offset, &error));
}

// --- the commands ---------------------------------------------------------------------------

int run(const std::string& cmd, std::string* out, std::string* err) {
  return test::run_shell(cmd, test::temp_path("bundle_command"), out, err);
}

class BundleCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    ubd_ = test::built_bin_dir() + "/ubd";
    if (!test::file_exists(ubd_)) GTEST_SKIP() << "ubd executable not built at " << ubd_;
    dir_ = test::temp_path("bundle_cmd");
    std::system(("rm -rf " + dir_ + " && mkdir -p " + dir_ + "/neg").c_str());
    // Stand-in "negatives" for the mechanics (the real ones are ../shared/data/negatives):
    // the golden frames and crops of them, so that both members fire often enough.
    for (const char* name : {"test640x480", "crop001501"}) {
      test::RgbImage img;
      ASSERT_TRUE(test::read_ppm(test::data_path(std::string("golden/") + name + ".ppm"), &img));
      cv::Mat rgb(img.height, img.width, CV_8UC3, img.pixels.data()), bgr;
      cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
      ASSERT_TRUE(cv::imwrite(dir_ + "/neg/" + name + ".png", bgr));
      if (std::string(name) == "test640x480") image_ = dir_ + "/neg/" + name + ".png";
    }
    shipped_ = test::data_path("../models/shipped/");
  }
  std::string ubd_, dir_, image_, shipped_;
};

TEST_F(BundleCommand, BuildsACalibratedBundleThatDetectEmitsWithMembersAndFullBodyBoxes) {
  std::string out, err;
  const std::string bundle = dir_ + "/b.ubm";
  ASSERT_EQ(run(ubd_ + "-offline bundle --member " + shipped_ + "ubd_upperbody_b.ubm --member " + shipped_ +
                    "acfinria.ubm:0.415,0.003,0.002 --label full_body --calibrate-neg " + dir_ +
                    "/neg --fppi 2,0.5 --out " + bundle,
                &out, &err),
            0)
      << err;
  EXPECT_NE(out.find("calibration on 2 person-free images"), std::string::npos) << out;
  EXPECT_NE(out.find("(reference)"), std::string::npos) << out;
  EXPECT_NE(out.find("2 members, one pyramid padded 16x12 px down to 40x40 px levels"), std::string::npos) << out;
  EXPECT_NE(out.find("label full_body"), std::string::npos) << out;
  // The printed calibration is the one stored.
  Opened o;
  ASSERT_EQ(o.open(test::read_bytes(bundle)), Status::kOk) << o.model.error();
  char stored[64];
  std::snprintf(stored, sizeof stored, "scale %.6g offset %.6g", static_cast<double>(o.model.mapping(1).score_scale),
                static_cast<double>(o.model.mapping(1).score_offset));
  EXPECT_NE(out.find(stored), std::string::npos) << stored << "\n" << out;
  EXPECT_NE(o.model.mapping(1).score_scale, 1.f);

  const std::string json = dir_ + "/b.json";
  ASSERT_EQ(run(ubd_ + " detect --no-pose --model " + bundle + " --json " + json + " " + image_, &out, &err), 0) << err;
  const std::string text = test::slurp(json);
  EXPECT_NE(text.find("\"member\": 0"), std::string::npos) << text;
  EXPECT_NE(text.find("\"member\": 1, \"full_body\": {\"x\": "), std::string::npos) << text;
  // A plain blob's JSON has neither.
  ASSERT_EQ(
      run(ubd_ + " detect --no-pose --model " + shipped_ + "acfinria.ubm --json " + json + " " + image_, &out, &err), 0)
      << err;
  EXPECT_EQ(test::slurp(json).find("\"member\""), std::string::npos);
}

// The false-positive count and scale/offset `bundle` printed for member m.
struct PrintedCalibration {
  long false_positives = -1;
  std::string mapping;  // "scale S offset O"
};
PrintedCalibration printed_calibration(const std::string& out, int m) {
  PrintedCalibration c;
  const std::size_t line = out.find("  member " + std::to_string(m) + " ");
  if (line == std::string::npos) return c;
  const std::string text = out.substr(line, out.find('\n', line) - line);
  const std::size_t fp = text.find(" false positives");
  std::size_t start = text.rfind(' ', text.find_last_not_of(' ', fp - 1)) + 1;
  c.false_positives = std::strtol(text.c_str() + start, nullptr, 10);
  c.mapping = text.substr(text.find("scale "));
  return c;
}

// --calibrate-street: street frames count as images, and only their detections clear of the
// person mask as false positives. With the negatives themselves as frames: masks that cover
// nothing double every count and keep the calibration (the same curves over twice the
// images); masks that cover everything add images but no false positive.
TEST_F(BundleCommand, StreetFramesCountOnlyDetectionsClearOfTheirMasks) {
  std::string out, err;
  const std::string members = " --member " + shipped_ + "ubd_upperbody_b.ubm --member " + shipped_ +
                              "acfinria.ubm:0.415,0.003,0.002 --fppi 2,0.5 --out " + dir_ + "/s.ubm";
  auto street = [&](const std::string& name, int mask_value) {
    const std::string d = dir_ + "/" + name;
    std::system(("mkdir -p " + d + "/frames " + d + "/person_masks").c_str());
    for (const char* stem : {"test640x480", "crop001501"}) {
      const cv::Mat frame = cv::imread(dir_ + "/neg/" + stem + ".png");
      EXPECT_TRUE(cv::imwrite(d + "/frames/" + stem + ".png", frame));
      EXPECT_TRUE(cv::imwrite(d + "/person_masks/" + stem + ".png",
                              cv::Mat(frame.rows, frame.cols, CV_8UC1, cv::Scalar(mask_value))));
    }
    return d;
  };
  ASSERT_EQ(run(ubd_ + "-offline bundle --calibrate-neg " + dir_ + "/neg" + members, &out, &err), 0) << err;
  const PrintedCalibration plain[] = {printed_calibration(out, 0), printed_calibration(out, 1)};
  ASSERT_GT(plain[0].false_positives, 0) << out;
  ASSERT_GT(plain[1].false_positives, 0) << out;

  ASSERT_EQ(
      run(ubd_ + "-offline bundle --calibrate-neg " + dir_ + "/neg --calibrate-street " + street("empty", 0) + members,
          &out, &err),
      0)
      << err;
  EXPECT_NE(out.find("calibration on 2 person-free images in " + dir_ + "/neg and 2 street frames in"),
            std::string::npos)
      << out;
  for (int m = 0; m < 2; ++m) {
    EXPECT_EQ(printed_calibration(out, m).false_positives, 2 * plain[m].false_positives) << out;
    EXPECT_EQ(printed_calibration(out, m).mapping, plain[m].mapping) << out;
  }

  // FPPI 2 over four images needs 8 detections per member: give points the halved rate reaches.
  const std::string full = street("full", 255);
  ASSERT_EQ(run(ubd_ + "-offline bundle --calibrate-neg " + dir_ + "/neg --calibrate-street " + full +
                    members.substr(0, members.find(" --fppi")) + " --fppi 1,0.25 --out " + dir_ + "/s.ubm",
                &out, &err),
            0)
      << err;
  for (int m = 0; m < 2; ++m) EXPECT_EQ(printed_calibration(out, m).false_positives, plain[m].false_positives) << out;

  // A frame without its mask, and street frames without negatives: refused, nothing written.
  std::remove((dir_ + "/s.ubm").c_str());
  std::remove((full + "/person_masks/crop001501.png").c_str());
  EXPECT_EQ(
      run(ubd_ + "-offline bundle --calibrate-neg " + dir_ + "/neg --calibrate-street " + full + members, &out, &err),
      1);
  EXPECT_NE(err.find("crop001501"), std::string::npos) << err;
  EXPECT_EQ(run(ubd_ + "-offline bundle --calibrate-street " + full + members, &out, &err), 2);
  EXPECT_NE(err.find("--calibrate-street adds frames to --calibrate-neg's images: give both"), std::string::npos)
      << err;
  EXPECT_FALSE(test::file_exists(dir_ + "/s.ubm"));
}

TEST_F(BundleCommand, ClearErrors) {
  std::string out, err;
  const std::string bundle = dir_ + "/x.ubm";
  const std::string ub_b = " --member " + shipped_ + "ubd_upperbody_b.ubm";
  const std::string acf = " --member " + shipped_ + "acfinria.ubm";
  struct Case {
    std::string options;  // of `ubd-offline bundle`, before --out
    int status;
    std::vector<std::string> said;  // each somewhere in stderr
  };
  const Case cases[] = {
      {" --member " + shipped_ + "ubd_upperbody_a.ubm" + acf,
       1,
       {"member 1 disagrees with member 0 on color_mode", "1 = " + shipped_ + "acfinria.ubm"}},  // which file
      {" --member " + dir_ + "/missing.ubm", 1, {"cannot read member blob"}},
      {acf + ":1,2", 2, {"expected BLOB[:a,b,c[:scale,offset]]"}},
      {ub_b + acf + ":0.415,0,0:2,1 --calibrate-neg " + dir_ + "/neg", 2, {"give one or the other"}},
      {ub_b + acf + " --calibrate-neg " + dir_ + "/nowhere", 1, {dir_ + "/nowhere"}},
      // Two images cannot give FPPI 1 and 0.1 with any confidence: said so, not guessed.
      {ub_b + acf + " --calibrate-neg " + dir_ + "/neg", 1, {"too few for two FPPI points"}},
      {ub_b + acf + " --calibrate-neg " + dir_ + "/neg --fppi 100,50", 1, {"never reach FPPI 100"}},
      // Numbers are the whole value, and the message names the option and what it was given.
      {ub_b + " --max-images 5x", 2, {"--max-images needs a positive integer, got '5x'"}},
      {ub_b + " --max-images 0", 2, {"--max-images needs a positive integer, got '0'"}},
      {ub_b + " --max-images 99999999999", 2, {"got '99999999999'"}},
      {ub_b + " --fppi 2,0.5x", 2, {"--fppi needs HI,LO with HI > LO > 0, got '2,0.5x'"}},
      {ub_b + " --fppi ' 2,0.5'", 2, {"got ' 2,0.5'"}},
      {ub_b + " --fppi 0.5,2", 2, {"got '0.5,2'"}},
      {ub_b + " --agree 0.5,1e39", 2, {"--agree needs IOU,WEIGHT", "got '0.5,1e39'"}},
      {ub_b + " --member-vote 0.5", 2, {"--member-vote needs --agree IOU,WEIGHT"}},
      {ub_b + " --agree 0.3,0.5 --member-vote 0", 2, {"--member-vote needs an IoU with 0 < IOU <= 1, got '0'"}},
      {ub_b + " --agree 0.3,0.5 --member-vote 0.5x", 2, {"got '0.5x'"}},
  };
  for (const Case& c : cases) {
    std::remove(bundle.c_str());
    EXPECT_EQ(run(ubd_ + "-offline bundle" + c.options + " --out " + bundle, &out, &err), c.status) << c.options;
    for (const std::string& s : c.said) EXPECT_NE(err.find(s), std::string::npos) << err;
    EXPECT_FALSE(test::file_exists(bundle)) << c.options;
  }
}

TEST_F(BundleCommand, StoresTheAgreementAndVotingSettingsItPrints) {
  std::string out, err;
  const std::string bundle = dir_ + "/v.ubm";
  ASSERT_EQ(run(ubd_ + "-offline bundle --member " + shipped_ + "ubd_upperbody_b.ubm --member " + shipped_ +
                    "acfinria.ubm:0.415,0.003,0.002:0.5,1 --agree 0.3,0.5 --box-vote --member-vote 0.5 --out " + bundle,
                &out, &err),
            0)
      << err;
  EXPECT_NE(out.find("box voting, box voting inside members at IoU >= 0.5)"), std::string::npos) << out;
  Opened o;
  ASSERT_EQ(o.open(test::read_bytes(bundle)), Status::kOk) << o.model.error();
  EXPECT_EQ(o.model.fusion(), bundle_blob::Fusion::kAgreement);
  EXPECT_TRUE(o.model.agreement().box_vote);
  EXPECT_EQ(o.model.agreement().member_vote_iou, 0.5f);
}

// A write that fails part way (here: past the file size limit, with SIGXFSZ ignored so that the
// write reports EFBIG) leaves no partial bundle behind, and an earlier bundle of that name intact.
TEST_F(BundleCommand, AFailedWriteLeavesNoPartialBundle) {
  std::string out, err;
  const std::string bundle = dir_ + "/partial.ubm";
  const std::string build = ubd_ + "-offline bundle --member " + shipped_ + "ubd_upperbody_b.ubm --out " + bundle;
  const std::string limited = "trap '' XFSZ; ulimit -f 64; exec " + build;
  ASSERT_EQ(run(limited, &out, &err), 1) << err;
  EXPECT_NE(err.find("cannot write"), std::string::npos) << err;
  EXPECT_EQ(err.find('\n'), err.size() - 1) << err;  // one line
  EXPECT_FALSE(test::file_exists(bundle));
  ASSERT_EQ(run(build, &out, &err), 0) << err;
  const std::vector<std::uint8_t> complete = test::read_bytes(bundle);
  ASSERT_GT(complete.size(), 64u * 1024u);  // larger than the limit above in any block unit
  ASSERT_EQ(run(limited, &out, &err), 1) << err;
  EXPECT_EQ(test::read_bytes(bundle), complete);
}

}  // namespace
}  // namespace ubd
