// Whole-file input (engine/cli/input_file.h): every refusal is one line naming the file and the
// reason, and a file that can be read comes back byte for byte, however long it is.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/cli/input_file.h"

namespace ubd::cli {
namespace {

class InputFile : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/ubd_input_file_XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { ASSERT_EQ(std::system(("rm -rf " + dir_).c_str()), 0); }

  std::string write(const std::string& name, const std::string& content) {
    const std::string path = dir_ + "/" + name;
    FILE* f = std::fopen(path.c_str(), "wb");
    EXPECT_NE(f, nullptr);
    if (f == nullptr) return path;
    EXPECT_EQ(std::fwrite(content.data(), 1, content.size(), f), content.size());
    std::fclose(f);
    return path;
  }

  std::string dir_;
};

bool one_line(const std::string& s) { return !s.empty() && s.find('\n') == std::string::npos; }

TEST_F(InputFile, MissingFileIsNamedWithTheReason) {
  std::vector<std::uint8_t> bytes{1, 2};
  std::string error;
  const std::string path = dir_ + "/absent.ubm";
  EXPECT_FALSE(read_whole_file(path, &bytes, &error, "model"));
  EXPECT_EQ(error, "cannot read model " + path + ": No such file or directory");
  EXPECT_TRUE(bytes.empty());
  EXPECT_FALSE(read_whole_file(path, &bytes, &error));
  EXPECT_EQ(error, "cannot read " + path + ": No such file or directory");
}

TEST_F(InputFile, DirectoryIsRefused) {
  std::string text = "left over";
  std::string error;
  EXPECT_FALSE(read_whole_file(dir_, &text, &error));
  EXPECT_EQ(error, "cannot read " + dir_ + ": it is a directory");
  EXPECT_TRUE(text.empty());
}

TEST_F(InputFile, UnreadableFileIsRefused) {
  const std::string path = write("secret.bin", "x");
  ASSERT_EQ(chmod(path.c_str(), 0), 0);
  if (geteuid() == 0) GTEST_SKIP() << "root reads a file without permissions";
  std::vector<std::uint8_t> bytes;
  std::string error;
  EXPECT_FALSE(read_whole_file(path, &bytes, &error));
  EXPECT_EQ(error, "cannot read " + path + ": Permission denied");
  EXPECT_TRUE(one_line(error));
}

TEST_F(InputFile, EmptyFileIsReadAsNoBytes) {
  const std::string path = write("empty", "");
  std::vector<std::uint8_t> bytes{9};
  std::string error;
  EXPECT_TRUE(read_whole_file(path, &bytes, &error)) << error;
  EXPECT_TRUE(bytes.empty());
  EXPECT_TRUE(error.empty());
}

TEST_F(InputFile, NormalFileComesBackByteForByte) {
  // Longer than one read chunk, with every byte value, NUL and CR/LF among them.
  std::string content;
  for (int i = 0; i < 200000; ++i) content.push_back(static_cast<char>((i * 7 + i / 256) & 0xFF));
  const std::string path = write("blob.ubm", content);
  std::vector<std::uint8_t> bytes;
  std::string text;
  std::string error;
  ASSERT_TRUE(read_whole_file(path, &bytes, &error)) << error;
  EXPECT_EQ(std::string(bytes.begin(), bytes.end()), content);
  ASSERT_TRUE(read_whole_file(path, &text, &error)) << error;
  EXPECT_EQ(text, content);
}

TEST_F(InputFile, LimitStopsTheReadOneBytePastIt) {
  const std::string path = write("big", std::string(100000, 'a'));
  std::vector<std::uint8_t> bytes;
  std::string error;
  ASSERT_TRUE(read_whole_file(path, &bytes, &error, "", 70001));
  EXPECT_EQ(bytes.size(), 70001u) << "a caller with a 70000-byte limit sees the file is larger";
  ASSERT_TRUE(read_whole_file(path, &bytes, &error, "", 200000));
  EXPECT_EQ(bytes.size(), 100000u);
}

}  // namespace
}  // namespace ubd::cli
