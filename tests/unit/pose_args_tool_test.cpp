// The pose commands' shared options (models/cli/pose_args.cpp) through the built `ubd-offline
// train-pose`: with --help the options are parsed and nothing runs, so a value that reads exits 0
// and one that does not exits 2 with one line naming the option and the value.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "tests/support/built_commands.h"

namespace ubd {
namespace {

class PoseOptions : public ::testing::Test {
 protected:
  void SetUp() override {
    offline_ = test::built_bin_dir() + "/ubd-offline";
    if (!test::file_exists(offline_)) GTEST_SKIP() << "ubd-offline executable not built at " << offline_;
    err_path_ = testing::TempDir() + "/ubd_pose_args_stderr.txt";
  }
  // Exit status of `train-pose OPTIONS --help`; its stderr in err_.
  int run(const std::string& options) {
    const int status = std::system(
        (offline_ + " train-pose " + options + " --help > /dev/null 2> " + err_path_).c_str());
    err_ = test::slurp(err_path_);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string offline_, err_path_, err_;
};

TEST_F(PoseOptions, ValuesInRangeAreTaken) {
  EXPECT_EQ(run("--per-class 0 --lambda 0.01 --max-active 150 --rank 100 --jitter 2 --test-via 48 --power 0.5 "
                "--threads 2 --seed 7 --luv-weight 3 --bag 2 --ridge 1e-3 --seeds 3 --folds 0 --det-min-score -2.5 "
                "--jitter-seed 9 --jitter-shift 0.1 --jitter-scale 0.2 --ranks 50,100 --caps 0,250 --ridges 0,0.1 "
                "--lambdas 3,10 --train-geometry 1.2,0,-0.1 --test-geometry 0.9,0.05,0 "
                "--cv-detector-like 0,0.1,0.02,0.1,0,0.2"),
            0)
      << err_;
  EXPECT_EQ(run("--folds 5"), 0) << err_;
}

TEST_F(PoseOptions, ValuesThatDoNotReadAreRefusedNamingOptionAndValue) {
  const char* const cases[][2] = {
      {"--per-class", "5x"},
      {"--per-class", "-1"},
      {"--lambda", "nan"},
      {"--max-active", "0"},
      {"--rank", "1e3"},
      {"--jitter", "-2"},
      {"--test-via", ""},
      {"--power", "0"},
      {"--threads", "0"},
      {"--threads", "2.5"},
      {"--seed", "-3"},
      {"--seed", "99999999999"},
      {"--luv-weight", "0"},
      {"--bag", "0"},
      {"--ridge", "-1"},
      {"--seeds", "0"},
      {"--folds", "1"},
      {"--folds", "-1"},
      {"--det-min-score", "low"},
      {"--jitter-seed", "7x"},
      {"--jitter-shift", "0.5"},
      {"--jitter-scale", " 0.1"},
      {"--ranks", "50,,100"},
      {"--caps", "10,x"},
      {"--ridges", "0.1,"},
      {"--lambdas", "3;10"},
      {"--train-geometry", "1,0,0x"},
      {"--test-geometry", "1,0"},
      {"--cv-detector-like", "0,0.1,0,0.1,0,-1"},
      {"--cv-detector-like", "0,0,0,0,0,0,0"},
  };
  for (const auto& c : cases) {
    const std::string option = c[0], value = c[1];
    EXPECT_EQ(run(option + " '" + value + "'"), 2) << option << " " << value;
    const std::string line = "train-pose: " + option + " ";
    EXPECT_EQ(err_.rfind(line, 0), 0u) << err_;
    EXPECT_NE(err_.find("got '" + value + "'"), std::string::npos) << err_;
    EXPECT_EQ(err_.find('\n'), err_.size() - 1) << err_;
  }
}

}  // namespace
}  // namespace ubd
