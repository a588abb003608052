// Helpers of the tests that run the built commands (build/<preset>/bin/ubd, ubd-offline) from
// their test executable (build/<preset>/tests/), and read what the commands wrote.
#pragma once

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace ubd::test {

// build/<preset>/bin beside the running test's build/<preset>/tests; "" when unknown.
inline std::string built_bin_dir() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  const std::string self(buf, static_cast<std::size_t>(n));
  return self.substr(0, self.find_last_of('/')) + "/../bin";
}

inline bool file_exists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0;
}

// The whole file, byte for byte; "" when it cannot be read.
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `cmd` in the shell with its stdout and stderr sent to `files`.out and `files`.err; returns
// the exit status (128 + N when the shell was killed by signal N, as a shell reports it) and,
// where asked, what it printed.
inline int run_shell(const std::string& cmd, const std::string& files, std::string* out, std::string* err) {
  const int status = std::system((cmd + " > " + files + ".out 2> " + files + ".err").c_str());
  if (out != nullptr) *out = slurp(files + ".out");
  if (err != nullptr) *err = slurp(files + ".err");
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// How often `what` occurs in `text` (overlapping occurrences count).
inline int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace ubd::test
