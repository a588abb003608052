// `ubd-offline eval-detect` through the built executable on the two-image PASCAL fixture, with a
// precomputed detection list (no detector runs): the --table file is the printed tables, and a
// table that cannot be written is a one-line error and a failed run, not a silent partial file;
// --iou X is stated in the tables, and a threshold outside (0, 1) is refused.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "tests/support/built_commands.h"
#include "tests/support/test_data.h"
#include "tests/support/temp_path.h"

namespace ubd {
namespace {

const std::string kDir = test::temp_path("eval_detect_cmd");
const std::string kOffline = test::built_bin_dir() + "/ubd-offline";

// `ubd-offline eval-detect` on the fixture with a fresh detection list, then OPTIONS: the exit
// status, and what it printed in *out and *err.
int eval_detect(const std::string& options, std::string* out, std::string* err) {
  std::system(("rm -rf " + kDir + " && mkdir -p " + kDir).c_str());
  // A few detections on both images; what they score does not matter here, only the tables.
  std::ofstream(kDir + "/d.csv") << "image,x,y,w,h,score\n"
                                 << "street01.png,0,0,20,40,2.0\n"
                                 << "street01.png,30,8,20,40,1.5\n"
                                 << "crop000001.png,2,2,10,10,0.5\n";
  return test::run_shell(kOffline + " eval-detect --data " + test::data_path("golden/pascal_fixture") +
                             " --views full --detections d=" + kDir + "/d.csv" + options,
                         kDir + "/command", out, err);
}

TEST(EvalDetectCommand, TableFileIsThePrintedTables) {
  if (!test::file_exists(kOffline)) GTEST_SKIP() << "ubd-offline not built at " << kOffline;
  std::string out, err;
  const std::string table = kDir + "/t.md";
  ASSERT_EQ(eval_detect(" --table " + table, &out, &err), 0) << err;
  EXPECT_NE(out.find("LAMR"), std::string::npos) << out;
  EXPECT_EQ(test::slurp(table), out);
}

TEST(EvalDetectCommand, UnwritableTableIsAOneLineErrorAndFailsTheRun) {
  if (!test::file_exists(kOffline)) GTEST_SKIP() << "ubd-offline not built at " << kOffline;
  std::string out, err;
  const std::string table = kDir + "/no_such_dir/t.md";
  EXPECT_EQ(eval_detect(" --table " + table, &out, &err), 1) << err;
  const std::size_t line = err.rfind('\n', err.size() - 2);
  const std::string last = err.substr(line == std::string::npos ? 0 : line + 1);
  EXPECT_EQ(last.rfind("eval-detect: --table: ", 0), 0u) << err;
  EXPECT_NE(last.find(table), std::string::npos) << err;
  EXPECT_FALSE(test::file_exists(table));
}

TEST(EvalDetectCommand, IouThresholdIsStatedAndBadOnesAreRefused) {
  if (!test::file_exists(kOffline)) GTEST_SKIP() << "ubd-offline not built at " << kOffline;
  std::string out, err;
  ASSERT_EQ(eval_detect(" --iou 0.3", &out, &err), 0) << err;
  EXPECT_NE(out.find("(matched at IoU > 0.3, not PASCAL's 0.5)"), std::string::npos) << out;
  ASSERT_EQ(eval_detect(" --iou 0.125", &out, &err), 0) << err;
  EXPECT_NE(out.find("(matched at IoU > 0.125, not PASCAL's 0.5)"), std::string::npos) << out;
  ASSERT_EQ(eval_detect("", &out, &err), 0) << err;
  EXPECT_EQ(out.find("matched at IoU"), std::string::npos) << out;
  for (const char* bad : {"0", "1", "0.3x", "-0.2", "nan"}) {
    EXPECT_EQ(eval_detect(std::string(" --iou ") + bad, &out, &err), 2) << bad;
    EXPECT_NE(err.find(std::string("eval-detect: --iou ") + bad + ": expected a number in (0, 1)"), std::string::npos)
        << err;
  }
}

// An empty item is a slip, not a request for no peer: refused before any peer is made.
TEST(EvalDetectCommand, PeerListsWithEmptyItemsAreRefused) {
  if (!test::file_exists(kOffline)) GTEST_SKIP() << "ubd-offline not built at " << kOffline;
  std::string out, err;
  for (const char* bad : {"hog,,haar", "hog,", ",hog", ""}) {
    EXPECT_EQ(eval_detect(std::string(" --peers '") + bad + "'", &out, &err), 2) << bad;
    EXPECT_EQ(err, std::string("eval-detect: --peers needs a comma list without empty items, got '") + bad + "'\n");
  }
}

}  // namespace
}  // namespace ubd
