#include "tests/support/test_data.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sys/stat.h>

namespace ubd::test {

std::string data_path(const std::string& relative) { return std::string(UBD_TEST_DATA_DIR) + "/" + relative; }

std::string shared_path(const std::string& relative) {
  // ../shared beside the checkout, or beside the folder holding it (a worktree under wt/).
  for (const char* up : {"/../../shared/", "/../../../shared/"}) {
    struct stat st {};
    const std::string p = std::string(UBD_TEST_DATA_DIR) + up + relative;
    if (stat(p.c_str(), &st) == 0) return p;
  }
  return std::string();
}

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return {};
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

std::vector<float> read_floats(const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_bytes(path);
  std::vector<float> out(bytes.size() / sizeof(float));
  for (std::size_t i = 0; i < out.size(); ++i) {
    const std::uint8_t* b = &bytes[i * 4];
    const std::uint32_t u = std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
                            std::uint32_t(b[3]) << 24;
    static_assert(sizeof(float) == 4, "float32 expected");
    __builtin_memcpy(&out[i], &u, 4);
  }
  return out;
}

bool read_ppm(const std::string& path, RgbImage* out) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  int w = 0, h = 0, maxval = 0;
  const bool header_ok = std::fscanf(f, "P6 %d %d %d", &w, &h, &maxval) == 3 && maxval == 255 && w > 0 && h > 0;
  if (!header_ok || std::fgetc(f) == EOF) {
    std::fclose(f);
    return false;
  }
  out->width = w;
  out->height = h;
  out->pixels.resize(static_cast<std::size_t>(w) * h * 3);
  const bool ok = std::fread(out->pixels.data(), 1, out->pixels.size(), f) == out->pixels.size();
  std::fclose(f);
  return ok;
}

RgbImage sample_crop(int w, int h) {
  RgbImage img;
  EXPECT_TRUE(read_ppm(data_path("golden/test640x480.ppm"), &img));
  RgbImage crop;
  crop.width = w;
  crop.height = h;
  crop.pixels.resize(static_cast<std::size_t>(w) * h * 3);
  for (int y = 0; y < h && !img.pixels.empty(); ++y)
    std::memcpy(&crop.pixels[static_cast<std::size_t>(y) * w * 3],
                &img.pixels[static_cast<std::size_t>(y) * img.width * 3], static_cast<std::size_t>(w) * 3);
  return crop;
}

}  // namespace ubd::test
