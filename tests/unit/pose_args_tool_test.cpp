// The pose commands' shared options (models/cli/pose_args.cpp) through the built `ubd-offline
// train-pose`: with --help the options are parsed and nothing runs, so a value that reads exits 0
// and one that does not exits 2 with one line naming the option and the value.
#include <gtest/gtest.h>

#include <string>

#include "tests/support/built_commands.h"
#include "tests/support/temp_path.h"

namespace ubd {
namespace {

const std::string kOffline = test::built_bin_dir() + "/ubd-offline";

// The exit status of `ubd-offline train-pose OPTIONS --help`; its stderr in *err.
int train_pose_help(const std::string& options, std::string* err) {
  return test::run_shell(kOffline + " train-pose " + options + " --help", test::temp_path("pose_args"), nullptr, err);
}

TEST(PoseOptions, ValuesInRangeAreTaken) {
  if (!test::file_exists(kOffline)) GTEST_SKIP() << "ubd-offline not built at " << kOffline;
  std::string err;
  EXPECT_EQ(train_pose_help(
                "--per-class 0 --lambda 0.01 --max-active 150 --rank 100 --jitter 2 --test-via 48 --power 0.5 "
                "--threads 2 --seed 7 --luv-weight 3 --bag 2 --ridge 1e-3 --seeds 3 --folds 0 --det-min-score -2.5 "
                "--jitter-seed 9 --jitter-shift 0.1 --jitter-scale 0.2 --ranks 50,100 --caps 0,250 --ridges 0,0.1 "
                "--lambdas 3,10 --train-geometry 1.2,0,-0.1 --test-geometry 0.9,0.05,0 "
                "--cv-detector-like 0,0.1,0.02,0.1,0,0.2 --mixes inria,tud --mixes peta --classifiers pinv,linear "
                "--classifier lasso --features hog,ms-a --rules share,residual-norm",
                &err),
            0)
      << err;
  EXPECT_EQ(train_pose_help("--folds 5", &err), 0) << err;
}

TEST(PoseOptions, ValuesThatDoNotReadAreRefusedNamingOptionAndValue) {
  if (!test::file_exists(kOffline)) GTEST_SKIP() << "ubd-offline not built at " << kOffline;
  std::string err;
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
      {"--mixes", "inria,,tud"},
      {"--mixes", "inria,"},
      {"--mixes", ",inria"},
      {"--mixes", ""},
      {"--classifiers", "pinv,,linear"},
      {"--classifiers", "pinv,"},
      {"--classifier", ""},
      {"--features", "hog,,ms-a"},
      {"--features", "hog,"},
      {"--features", ""},
      {"--rules", "share,,balanced"},
      {"--rules", "share,"},
      {"--rules", ",share"},
  };
  for (const auto& c : cases) {
    const std::string option = c[0], value = c[1];
    EXPECT_EQ(train_pose_help(option + " '" + value + "'", &err), 2) << option << " " << value;
    const std::string line = "train-pose: " + option + " ";
    EXPECT_EQ(err.rfind(line, 0), 0u) << err;
    EXPECT_NE(err.find("got '" + value + "'"), std::string::npos) << err;
    EXPECT_EQ(err.find('\n'), err.size() - 1) << err;
  }
}

// An item that is there but is not a feature or a rule: the command's own line, exit 2.
TEST(PoseOptions, UnknownFeaturesAndRulesAreRefused) {
  if (!test::file_exists(kOffline)) GTEST_SKIP() << "ubd-offline not built at " << kOffline;
  std::string err;
  EXPECT_EQ(train_pose_help("--features hog,ms-x", &err), 2);
  EXPECT_EQ(err, "train-pose: bad feature list 'hog,ms-x'\n");
  EXPECT_EQ(train_pose_help("--rules share,median", &err), 2);
  EXPECT_EQ(err, "train-pose: unknown decision rule 'median'\n");
}

}  // namespace
}  // namespace ubd
