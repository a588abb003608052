#include "models/eval/detection_csv.h"

#include <cstdio>
#include <fstream>

#include "models/eval/image_box_csv.h"

namespace ubd::eval {

bool read_detection_csv(const std::string& path, DetectionsByImage* out, std::string* error) {
  out->clear();
  return read_image_box_csv(
      path, "detections file", "image,x,y,w,h,score", 5,
      [out](const std::string& image, const float* v, int, std::string*) {
        (*out)[image].push_back(Detection{Box{v[0], v[1], v[2], v[3]}, v[4]});
        return true;
      },
      error);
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
