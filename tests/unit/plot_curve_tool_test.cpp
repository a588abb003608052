// `ubd-offline plot-curve` run as a user runs it: a CSV of points becomes a PNG chart with one
// coloured line per series; a malformed CSV, a missing file or bad options give a one-line error,
// exit non-zero and leave no output behind (nor touch an existing one).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "tests/support/built_commands.h"
#include "tests/support/temp_path.h"

namespace {

using ubd::test::built_bin_dir;
using ubd::test::file_exists;
using ubd::test::slurp;

class PlotCurve : public testing::Test {
 protected:
  void SetUp() override {
    offline_ = built_bin_dir() + "/ubd-offline";
    if (!file_exists(offline_)) GTEST_SKIP() << "ubd-offline not built at " << offline_;
    dir_ = ubd::test::temp_path("plot_curve");
    std::system(("rm -rf " + dir_ + " && mkdir -p " + dir_).c_str());
  }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ + "/" + name) << text; }
  // Exit status of the command; its stderr goes to dir_/run.err.
  int run(const std::string& args) {
    return ubd::test::run_shell(offline_ + " plot-curve " + args, dir_ + "/run", nullptr, nullptr);
  }
  std::string err() { return slurp(dir_ + "/run.err"); }
  std::string offline_, dir_;
};

TEST_F(PlotCurve, DrawsOneColouredLinePerSeries) {
  write("curve.csv",
        "series,x,y\nfull body,190,53\nfull body,380,47.1\nfull body,761,41\nhalf body,380,52.2\nhalf body,761,55.4\n");
  const std::string png = dir_ + "/curve.png";
  ASSERT_EQ(run("--csv " + dir_ + "/curve.csv --out " + png + " --log-x --title t --x-label n --y-label LAMR"), 0)
      << err();
  const cv::Mat img = cv::imread(png, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 800);
  EXPECT_EQ(img.rows, 600);
  // The first two palette colours (BGR) are the two series' lines.
  int first = 0, second = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      first += p == cv::Vec3b(180, 119, 31);
      second += p == cv::Vec3b(14, 127, 255);
    }
  EXPECT_GT(first, 200) << "the full-body line";
  EXPECT_GT(second, 50) << "the half-body line";
}

TEST_F(PlotCurve, BadInputIsOneLineAndLeavesNoOutput) {
  write("bad.csv", "series,x,y\nfull body,190,53\nfull body,zz,47\n");
  write("empty.csv", "series,x,y\n");
  write("neg.csv", "series,x,y\na,0,1\n");
  const std::string out = dir_ + "/out.png";
  struct Case {
    std::string args, message;
    int status;
  } cases[] = {
      {"--csv " + dir_ + "/bad.csv --out " + out, "bad.csv:3: expected series,x,y", 1},
      {"--csv " + dir_ + "/empty.csv --out " + out, "has no points", 1},
      {"--csv " + dir_ + "/missing.csv --out " + out, "cannot read", 1},
      {"--csv " + dir_ + "/neg.csv --out " + out + " --log-x", "x must be > 0", 1},
      {"--csv " + dir_ + "/neg.csv --out " + out + " --y-range 5,1", "--y-range expects", 2},
      {"--csv " + dir_ + "/neg.csv", "--csv and --out are required", 2},
      {"--csv " + dir_ + "/neg.csv --out " + dir_ + "/no/such/dir/x.png", "cannot create", 1},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(run(c.args), c.status) << c.args;
    const std::string e = err();
    EXPECT_NE(e.find(c.message), std::string::npos) << c.args << " -> " << e;
    EXPECT_EQ(ubd::test::count_of(e, "plot-curve:"), 1) << "one error line: " << e;
    EXPECT_FALSE(file_exists(out)) << c.args;
  }
  // A failing run leaves an existing chart as it was.
  write("out.png", "previous");
  EXPECT_EQ(run("--csv " + dir_ + "/bad.csv --out " + out), 1);
  EXPECT_EQ(slurp(out), "previous");
}

}  // namespace
