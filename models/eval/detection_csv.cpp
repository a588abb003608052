#include "models/eval/detection_csv.h"

#include <cstdio>
#include <fstream>

namespace ubd::eval {

bool read_detection_csv(const std::string& path, DetectionsByImage* out, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = "cannot open detections file " + path;
    return false;
  }
  out->clear();
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::size_t comma = line.find(',');
    Detection d;
    if (comma == std::string::npos ||
        std::sscanf(line.c_str() + comma + 1, "%f,%f,%f,%f,%f", &d.box.x, &d.box.y, &d.box.w, &d.box.h,
                    &d.score) != 5) {
      if (line_no == 1) continue;  // header
      *error = path + ":" + std::to_string(line_no) + ": expected image,x,y,w,h,score";
      return false;
    }
    (*out)[line.substr(0, comma)].push_back(d);
  }
  return true;
}

bool write_detection_csv(const std::string& path, const DetectionsByImage& d, std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) {
    *error = "cannot write " + path;
    return false;
  }
  std::fprintf(f, "image,x,y,w,h,score\n");
  for (const auto& [image, dets] : d)
    for (const auto& x : dets)
      std::fprintf(f, "%s,%.3f,%.3f,%.3f,%.3f,%.6g\n", image.c_str(), x.box.x, x.box.y, x.box.w, x.box.h, x.score);
  const bool ok = std::fclose(f) == 0;
  if (!ok) *error = "cannot write " + path;
  return ok;
}

}  // namespace ubd::eval
