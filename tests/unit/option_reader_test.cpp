// The commands' option reader (engine/cli/option_reader.h): options in order, each value taken
// once, and a missing value is the one-line usage error every command gives, exit status 2.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/cli/option_reader.h"

namespace ubd::cli {
namespace {

struct Argv {
  explicit Argv(std::vector<std::string> words) : text(std::move(words)) {
    for (std::string& w : text) pointers.push_back(&w[0]);
  }
  int argc() const { return static_cast<int>(pointers.size()); }
  char** argv() { return pointers.data(); }
  std::vector<std::string> text;
  std::vector<char*> pointers;
};

TEST(OptionReader, WalksOptionsAndTakesValues) {
  Argv a({"cmd", "--model", "m.ubm", "--flag", "input.ppm", "--out", ""});
  OptionReader args("cmd", a.argc(), a.argv());
  std::vector<std::string> seen;
  while (args.next()) {
    if (args.is("--model") || args.is("--out")) seen.push_back(args.option() + "=" + args.value());
    else seen.push_back(args.option());
  }
  EXPECT_EQ(seen, (std::vector<std::string>{"--model=m.ubm", "--flag", "input.ppm", "--out="}));
  EXPECT_FALSE(args.next()) << "past the end it stays there";
}

TEST(OptionReader, NoArgumentsIsNoOption) {
  Argv a({"cmd"});
  OptionReader args("cmd", a.argc(), a.argv());
  EXPECT_FALSE(args.next());
}

TEST(OptionReader, MissingValueIsAUsageError) {
  Argv a({"detect", "in.ppm", "--model"});
  OptionReader args("ubd detect", a.argc(), a.argv());
  ASSERT_TRUE(args.next());
  ASSERT_TRUE(args.next());
  EXPECT_EXIT(args.value(), testing::ExitedWithCode(2), "^ubd detect: --model needs a value\n$");
}

TEST(OptionReader, MissingValueIsFollowedByTheUsageWhereGiven) {
  Argv a({"pos-boxes", "--data"});
  OptionReader args("pos-boxes", a.argc(), a.argv(), "usage: pos-boxes --data DIR\n");
  ASSERT_TRUE(args.next());
  EXPECT_EXIT(args.value(), testing::ExitedWithCode(2),
              "^pos-boxes: --data needs a value\nusage: pos-boxes --data DIR\n$");
}

}  // namespace
}  // namespace ubd::cli
