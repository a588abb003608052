#include "engine/cli/box_csv.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace ubd::cli {

bool read_boxes(const std::string& path, std::vector<BoxRow>* rows, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = "cannot read " + path;
    return false;
  }
  return parse_boxes(in, path, rows, error);
}

bool parse_boxes(std::istream& in, const std::string& path, std::vector<BoxRow>* rows, std::string* error) {
  const std::size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "image,x,y,w,h") {
    *error = path + ": header must be image,x,y,w,h";
    return false;
  }
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string cells[5];
    int k = 0;
    while (k < 5 && std::getline(ss, cells[k], ',')) ++k;
    float v[4];
    bool ok = k == 5;
    for (int i = 0; ok && i < 4; ++i) {
      char* end = nullptr;
      v[i] = std::strtof(cells[i + 1].c_str(), &end);
      ok = end != cells[i + 1].c_str() && *end == '\0';
    }
    if (!ok) {
      *error = path + ":" + std::to_string(number) + ": expected image,x,y,w,h with numbers";
      return false;
    }
    for (int i = 0; i < 4; ++i)
      if (!std::isfinite(v[i])) {  // strtof accepts nan and inf, which JSON cannot hold
        *error = path + ":" + std::to_string(number) + ": box value '" + cells[i + 1] + "' is not a finite number";
        return false;
      }
    BoxRow r;
    r.image = (!cells[0].empty() && cells[0][0] == '/') ? cells[0] : dir + cells[0];
    r.box = Box{v[0], v[1], v[2], v[3]};
    rows->push_back(r);
  }
  return true;
}

}  // namespace ubd::cli
