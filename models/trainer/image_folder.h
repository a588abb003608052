// Listing and loading the trainer's image folders, with the refusals the trainer owes its
// user: a missing or empty folder and an unreadable image are errors naming the path.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace ubd::train {

// Image files (png, jpg, jpeg, ppm, pgm, bmp; any case) directly in `dir`, sorted by name.
bool list_images(const std::string& dir, std::vector<std::string>* paths, std::string* error);

// 8-bit BGR; grey files are expanded to three equal channels (LUV models need colour input).
bool load_bgr(const std::string& path, cv::Mat* out, std::string* error);

}  // namespace ubd::train
