#include "engine/cli/model_locator.h"

#include <algorithm>
#include <dirent.h>
#include <unistd.h>
#include <vector>

namespace ubd::cli {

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
  std::vector<std::string> blobs;
  if (DIR* d = opendir(dir.c_str())) {
    while (const dirent* e = readdir(d)) {
      const std::string name = e->d_name;
      if (name.size() > 4 && name.compare(name.size() - 4, 4, ".ubm") == 0) blobs.push_back(name);
    }
    closedir(d);
  }
  if (blobs.empty()) {
    *error = "no model given and no *.ubm in " + dir + " (use --model BLOB)";
    return "";
  }
  std::sort(blobs.begin(), blobs.end());
  return dir + "/" + blobs.front();
}

}  // namespace ubd::cli
