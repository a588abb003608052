#include "models/trainer/image_folder.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

namespace ubd::train {
namespace fs = std::filesystem;

bool list_images(const std::string& dir, std::vector<std::string>* paths, std::string* error) {
  paths->clear();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    *error = "image folder " + dir + " does not exist or is not a directory";
    return false;
  }
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file()) continue;
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".ppm" || ext == ".pgm" || ext == ".bmp")
      paths->push_back(e.path().string());
  }
  std::sort(paths->begin(), paths->end());
  if (paths->empty()) {
    *error = "image folder " + dir + " holds no images (png/jpg/ppm/pgm/bmp)";
    return false;
  }
  return true;
}

bool load_bgr(const std::string& path, cv::Mat* out, std::string* error) {
  *out = cv::imread(path, cv::IMREAD_COLOR);
  if (out->empty() || out->type() != CV_8UC3) {
    *error = "cannot read image " + path;
    return false;
  }
  return true;
}

}  // namespace ubd::train
