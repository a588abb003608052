#include "engine/cli/model_locator.h"

#include "engine/blob/blob_format.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <dirent.h>
#include <unistd.h>
#include <vector>

namespace ubd::cli {
namespace {

// Reads just the blob header: is this a detector blob or a detector bundle?
bool is_detector_blob(const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  blob::BlobHeader h{};
  const bool read = std::fread(&h, sizeof h, 1, f) == 1;
  std::fclose(f);
  return read && std::memcmp(h.magic, blob::kMagic, sizeof h.magic) == 0 &&
         (h.model_kind == blob::kKindDetector || h.model_kind == blob::kKindDetectorBundle);
}

}  // namespace

std::string executable_dir() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  const std::string path(buf, static_cast<std::size_t>(n));
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

std::string default_model_path(std::string* error) {
  const std::string dir = executable_dir() + "/models";
  // The default by name first: no directory listing needed (32-bit readdir() can fail on a
  // 64-bit file system's inode numbers).
  if (is_detector_blob(dir + "/" + kDefaultModelName)) return dir + "/" + kDefaultModelName;
  std::vector<std::string> blobs;
  if (DIR* d = opendir(dir.c_str())) {
    while (const dirent* e = readdir(d)) {
      const std::string name = e->d_name;
      if (name.size() > 4 && name.compare(name.size() - 4, 4, ".ubm") == 0) blobs.push_back(name);
    }
    closedir(d);
  }
  std::sort(blobs.begin(), blobs.end());
  if (std::find(blobs.begin(), blobs.end(), kDefaultModelName) != blobs.end()) return dir + "/" + kDefaultModelName;
  for (const std::string& name : blobs)
    if (is_detector_blob(dir + "/" + name)) return dir + "/" + name;
  *error = "no model given and no detector *.ubm in " + dir + " (use --model BLOB)";
  return "";
}

}  // namespace ubd::cli
