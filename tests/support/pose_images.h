// Synthetic frames of the pose tests: 8-bit grey or interleaved B, G, R images filled with
// seeded noise, and their left-right mirror images (the mirror-symmetry checks).
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "engine/core/image_view.h"

namespace ubd::test {

struct PixelImage {
  int w = 0, h = 0;
  std::vector<std::uint8_t> px;  // row-major, channels() bytes a pixel
  PixelFormat format = PixelFormat::kGray8;
  int channels() const { return format == PixelFormat::kGray8 ? 1 : 3; }
  ImageView view() const { return ImageView{px.data(), w, h, channels() * w, format}; }
};

inline PixelImage blank_image(int w, int h, PixelFormat format) {
  PixelImage img{w, h, {}, format};
  img.px.resize(static_cast<std::size_t>(w) * h * img.channels());
  return img;
}

// Noise from a linear congruential generator (the top byte of each step).
inline PixelImage lcg_noise_image(int w, int h, PixelFormat format, unsigned seed) {
  PixelImage img = blank_image(w, h, format);
  unsigned s = seed;
  for (auto& p : img.px) p = static_cast<std::uint8_t>((s = s * 1103515245u + 12345u) >> 24);
  return img;
}

// Noise from std::mt19937 (the low byte of each draw).
inline PixelImage mt_noise_image(int w, int h, PixelFormat format, unsigned seed) {
  PixelImage img = blank_image(w, h, format);
  std::mt19937 rng(seed);
  for (auto& p : img.px) p = static_cast<std::uint8_t>(rng() & 255);
  return img;
}

inline PixelImage mirrored(const PixelImage& img) {
  PixelImage m = img;
  const int c = img.channels();
  for (int y = 0; y < img.h; ++y)
    for (int x = 0; x < img.w; ++x)
      for (int k = 0; k < c; ++k)
        m.px[(static_cast<std::size_t>(y) * img.w + x) * c + k] =
            img.px[(static_cast<std::size_t>(y) * img.w + img.w - 1 - x) * c + k];
  return m;
}

}  // namespace ubd::test
