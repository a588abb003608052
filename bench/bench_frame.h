// The 640x480 frame the channel and pyramid benchmarks run on: tests/golden/test640x480.ppm,
// or a synthetic texture when it cannot be read (a checkout without the golden files).
#pragma once

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace ubd::bench {

constexpr int kFrameW = 640, kFrameH = 480;

// Binary PPM (P6, maxval 255) without comments, as written for tests/golden.
inline bool read_ppm(const std::string& path, std::vector<std::uint8_t>* rgb) {
  std::ifstream f(path, std::ios::binary);
  std::string magic;
  int w = 0, h = 0, maxval = 0;
  if (!(f >> magic >> w >> h >> maxval) || magic != "P6" || w != kFrameW || h != kFrameH || maxval != 255) return false;
  f.get();
  rgb->resize(static_cast<std::size_t>(w) * h * 3);
  return static_cast<bool>(f.read(reinterpret_cast<char*>(rgb->data()), static_cast<std::streamsize>(rgb->size())));
}

// RGB8, kFrameW * 3 bytes per row.
inline const std::vector<std::uint8_t>& frame_rgb() {
  static const std::vector<std::uint8_t> rgb = [] {
    std::vector<std::uint8_t> px;
    if (read_ppm(std::string(UBD_SOURCE_DIR) + "/tests/golden/test640x480.ppm", &px)) return px;
    px.resize(static_cast<std::size_t>(kFrameW) * kFrameH * 3);
    for (int y = 0; y < kFrameH; ++y)
      for (int x = 0; x < kFrameW; ++x)
        for (int c = 0; c < 3; ++c)
          px[(static_cast<std::size_t>(y) * kFrameW + x) * 3 + c] = static_cast<std::uint8_t>(
              (x * (c + 3) + y * (7 - c)) ^ (x * y >> 6));
    return px;
  }();
  return rgb;
}

}  // namespace ubd::bench
