// Test helpers: locating checked-in data, reading raw golden arrays and PPM images.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/image_view.h"

namespace ubd::test {

// Path of a file under tests/ (e.g. "golden/luv.bin"); works from any build directory.
std::string data_path(const std::string& relative);
// Path under ../shared/ next to the checkout, or "" when that tree is absent (tests then skip).
std::string shared_path(const std::string& relative);

// Raw little-endian float32 file; empty vector when unreadable.
std::vector<float> read_floats(const std::string& path);
std::vector<std::uint8_t> read_bytes(const std::string& path);

// Binary PPM (P6, maxval 255), RGB order.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width*height*3, row-major
  ImageView view() const {
    return ImageView{pixels.data(), width, height, static_cast<std::ptrdiff_t>(width) * 3, PixelFormat::kRgb8};
  }
};
bool read_ppm(const std::string& path, RgbImage* out);
// The top-left w x h of the checked-in 640x480 image (golden/test640x480.ppm); a gtest failure
// (and zero pixels) when it cannot be read.
RgbImage sample_crop(int w, int h);

// Element (r, c, k) of a Matlab column-major H x W x C array.
inline float matlab_at(const std::vector<float>& a, int h, int w, int r, int c, int k) {
  return a[static_cast<std::size_t>(r) + static_cast<std::size_t>(c) * h + static_cast<std::size_t>(k) * h * w];
}

}  // namespace ubd::test
