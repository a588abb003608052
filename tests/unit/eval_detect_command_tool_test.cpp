// `ubd-offline eval-detect` through the built executable on the two-image PASCAL fixture, with a
// precomputed detection list (no detector runs): the --table file is the printed tables, and a
// table that cannot be written is a one-line error and a failed run, not a silent partial file.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "tests/support/built_commands.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

class EvalDetectCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    offline_ = test::built_bin_dir() + "/ubd-offline";
    if (!test::file_exists(offline_)) GTEST_SKIP() << "ubd-offline executable not built at " << offline_;
    dir_ = testing::TempDir() + "/ubd_eval_detect_cmd";
    std::system(("rm -rf " + dir_ + " && mkdir -p " + dir_).c_str());
    // A few detections on both images; what they score does not matter here, only the tables.
    std::ofstream(dir_ + "/d.csv") << "image,x,y,w,h,score\n"
                                   << "street01.png,0,0,20,40,2.0\n"
                                   << "street01.png,30,8,20,40,1.5\n"
                                   << "crop000001.png,2,2,10,10,0.5\n";
  }
  // Exit status; stdout and stderr in out_ and err_.
  int run(const std::string& options) {
    const std::string cmd = offline_ + " eval-detect --data " + test::data_path("golden/pascal_fixture") +
                            " --views full --detections d=" + dir_ + "/d.csv" + options + " > " + dir_ +
                            "/out.txt 2> " + dir_ + "/err.txt";
    const int status = std::system(cmd.c_str());
    out_ = test::slurp(dir_ + "/out.txt");
    err_ = test::slurp(dir_ + "/err.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string offline_, dir_, out_, err_;
};

TEST_F(EvalDetectCommand, TableFileIsThePrintedTables) {
  const std::string table = dir_ + "/t.md";
  ASSERT_EQ(run(" --table " + table), 0) << err_;
  EXPECT_NE(out_.find("LAMR"), std::string::npos) << out_;
  EXPECT_EQ(test::slurp(table), out_);
}

TEST_F(EvalDetectCommand, UnwritableTableIsAOneLineErrorAndFailsTheRun) {
  const std::string table = dir_ + "/no_such_dir/t.md";
  EXPECT_EQ(run(" --table " + table), 1) << err_;
  const std::size_t line = err_.rfind('\n', err_.size() - 2);
  const std::string last = err_.substr(line == std::string::npos ? 0 : line + 1);
  EXPECT_EQ(last.rfind("eval-detect: --table: ", 0), 0u) << err_;
  EXPECT_NE(last.find(table), std::string::npos) << err_;
  EXPECT_FALSE(test::file_exists(table));
}

}  // namespace
}  // namespace ubd
