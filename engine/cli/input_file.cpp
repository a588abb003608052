#include "engine/cli/input_file.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace ubd::cli {
namespace {

template <typename Buffer>
bool read_into(const std::string& path, Buffer* out, std::string* error, const std::string& what, std::size_t limit) {
  out->clear();
  const std::string name = what.empty() ? path : what + " " + path;
  // fopen succeeds on a directory and the first read fails with EISDIR; saying so up front
  // keeps the reason the same on every libc.
  struct stat st {};
  if (stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    *error = "cannot read " + name + ": it is a directory";
    return false;
  }
  FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    *error = "cannot read " + name + ": " + std::strerror(errno);
    return false;
  }
  char chunk[65536];
  std::size_t n = 0;
  errno = 0;
  while (out->size() < limit && (n = std::fread(chunk, 1, std::min(sizeof chunk, limit - out->size()), f)) > 0)
    out->insert(out->end(), chunk, chunk + n);
  const bool failed = std::ferror(f) != 0;
  const int reason = errno;
  std::fclose(f);
  if (failed) {
    out->clear();
    *error = "cannot read " + name + ": " + (reason != 0 ? std::strerror(reason) : "read error");
    return false;
  }
  return true;
}

}  // namespace

bool read_whole_file(const std::string& path, std::vector<std::uint8_t>* bytes, std::string* error,
                     const std::string& what, std::size_t limit) {
  return read_into(path, bytes, error, what, limit);
}

bool read_whole_file(const std::string& path, std::string* text, std::string* error, const std::string& what,
                     std::size_t limit) {
  return read_into(path, text, error, what, limit);
}

}  // namespace ubd::cli
