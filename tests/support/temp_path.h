// Scratch paths that belong to the running test process alone, so that two test runs at once
// (two checkouts, or two ctest processes over one build) never write, read or delete each
// other's files: a folder testing::TempDir()/ubd_test_<pid> (TempDir(): TEST_TMPDIR, TMPDIR or
// /tmp), made on first use and removed with everything in it when the process exits normally.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace ubd::test {
namespace detail {

struct ProcessTempDir {
  pid_t owner = getpid();
  std::string path = ::testing::TempDir() + "ubd_test_" + std::to_string(owner);

  // A folder left by a crashed earlier process of the same id is not this run's.
  ProcessTempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
    std::filesystem::create_directories(path);
  }
  // Only the process that made it: a forked child that calls exit() must not take it away.
  ~ProcessTempDir() {
    std::error_code ec;
    if (getpid() == owner) std::filesystem::remove_all(path, ec);
  }
};

}  // namespace detail

// The folder of this process's own (TempDir() ends with the separator; this does not).
inline const std::string& process_temp_dir() {
  static const detail::ProcessTempDir dir;
  return dir.path;
}

// A file or folder name inside process_temp_dir(); nothing is created.
inline std::string temp_path(const std::string& name) { return process_temp_dir() + "/" + name; }

}  // namespace ubd::test
