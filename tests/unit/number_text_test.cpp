// The commands' number and list parser (engine/cli/number_text.h): the whole text is
// the number or nothing is read; lists refuse empty items; ranges are inclusive and checked
// per item; integers that an int cannot hold are refused, not wrapped.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/cli/number_text.h"

namespace ubd::cli {
namespace {

TEST(NumberText, DoublesReadWholeTextOnly) {
  double v = 7;
  EXPECT_TRUE(parse_double("0.25", &v));
  EXPECT_EQ(v, 0.25);
  EXPECT_TRUE(parse_double("-3e2", &v));
  EXPECT_EQ(v, -300.0);
  for (const char* bad : {"", " 1", "1 ", "1x", "0.5.", "x", ",", "nan", "inf", "-inf", "1e999"}) {
    v = 7;
    EXPECT_FALSE(parse_double(bad, &v)) << "'" << bad << "'";
    EXPECT_EQ(v, 7) << "a refused text leaves the value: '" << bad << "'";
  }
}

TEST(NumberText, DoubleRangesAreInclusive) {
  double v = 0;
  EXPECT_TRUE(parse_double("1", &v, 1, 4));
  EXPECT_TRUE(parse_double("4", &v, 1, 4));
  EXPECT_FALSE(parse_double("0.999", &v, 1, 4));
  EXPECT_FALSE(parse_double("4.001", &v, 1, 4));
  EXPECT_FALSE(parse_double("-46", &v, -45, 45));
}

TEST(NumberText, IntsRefuseFractionsGarbageAndOverflow) {
  int v = 7;
  EXPECT_TRUE(parse_int("-12", &v));
  EXPECT_EQ(v, -12);
  EXPECT_TRUE(parse_int("2147483647", &v));
  EXPECT_EQ(v, 2147483647);
  for (const char* bad : {"", " 3", "3 ", "3x", "1.5", "1e3", "2147483648", "-2147483649", "99999999999999999999"}) {
    v = 7;
    EXPECT_FALSE(parse_int(bad, &v)) << "'" << bad << "'";
    EXPECT_EQ(v, 7) << "'" << bad << "'";
  }
  EXPECT_TRUE(parse_int("0", &v, 0));
  EXPECT_FALSE(parse_int("-1", &v, 0));
  EXPECT_FALSE(parse_int("11", &v, 0, 10));
}

TEST(NumberText, ListsReadEveryItem) {
  std::vector<double> d;
  ASSERT_TRUE(parse_double_list("-3,0,3.5", &d));
  EXPECT_EQ(d, (std::vector<double>{-3, 0, 3.5}));
  ASSERT_TRUE(parse_double_list("2", &d));
  EXPECT_EQ(d, (std::vector<double>{2}));
  std::vector<int> i;
  ASSERT_TRUE(parse_int_list("32,128,512", &i));
  EXPECT_EQ(i, (std::vector<int>{32, 128, 512}));
}

TEST(NumberText, ListsRefuseEmptyItemsAndBadItems) {
  std::vector<double> d{9};
  for (const char* bad : {"", ",", "1,", ",1", "1,,2", "1;2", "1, 2", "1,2x", "1,nan"}) {
    d = {9};
    EXPECT_FALSE(parse_double_list(bad, &d)) << "'" << bad << "'";
    EXPECT_TRUE(d.empty()) << "'" << bad << "'";
  }
  std::vector<int> i;
  for (const char* bad : {"", "1,", "4,2.5", "3,99999999999"}) EXPECT_FALSE(parse_int_list(bad, &i)) << bad;
}

TEST(NumberText, ListRangesApplyToEachItem) {
  std::vector<double> d;
  EXPECT_TRUE(parse_double_list("1,2.5,4", &d, 1, 4));
  EXPECT_FALSE(parse_double_list("1,4.5", &d, 1, 4));
  EXPECT_FALSE(parse_double_list("0.5,2", &d, 1, 4));
  std::vector<int> i;
  EXPECT_TRUE(parse_int_list("0,3", &i, 0));
  EXPECT_FALSE(parse_int_list("3,-1", &i, 0));
}

TEST(NumberText, NameListsKeepItemsAndRefuseEmptyOnes) {
  std::vector<std::string> n;
  ASSERT_TRUE(parse_name_list("inria,tud+peta,x y", &n));
  EXPECT_EQ(n, (std::vector<std::string>{"inria", "tud+peta", "x y"}));
  for (const char* bad : {"", ",", "a,", ",a", "a,,b"}) {
    n = {"left"};
    EXPECT_FALSE(parse_name_list(bad, &n)) << "'" << bad << "'";
    EXPECT_TRUE(n.empty()) << "'" << bad << "'";
  }
}

}  // namespace
}  // namespace ubd::cli
