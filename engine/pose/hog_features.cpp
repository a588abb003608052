#include "engine/pose/hog_features.h"

#include <cmath>

#include "engine/pose/pose_feature_set.h"

namespace ubd {
namespace {

constexpr int kN = kPoseCropSize;
constexpr float kPi = 3.14159265358979f;

// Magnitude and orientation (folded into [0, pi)) of every pixel.
void gradients(const std::uint8_t* grey, float* mag, float* ori) {
  const float scale = 1.0f / 255.0f;
  for (int y = 0; y < kN; ++y) {
    const int ym = y > 0 ? y - 1 : y, yp = y < kN - 1 ? y + 1 : y;
    for (int x = 0; x < kN; ++x) {
      const int xm = x > 0 ? x - 1 : x, xp = x < kN - 1 ? x + 1 : x;
      const float gx = (grey[y * kN + xp] - grey[y * kN + xm]) * scale / static_cast<float>(xp - xm);
      const float gy = (grey[yp * kN + x] - grey[ym * kN + x]) * scale / static_cast<float>(yp - ym);
      mag[y * kN + x] = std::sqrt(gx * gx + gy * gy);
      float o = std::atan2(gy, gx);
      if (o < 0) o += kPi;
      if (o >= kPi) o -= kPi;
      ori[y * kN + x] = o;
    }
  }
}

// Histograms of one level (cell side c) into out[(cy * cells + cx) * 9 + bin].
void level_histograms(const float* mag, const float* ori, int c, float* out) {
  const int cells = kN / c;
  for (int i = 0; i < cells * cells * kHogBins; ++i) out[i] = 0.0f;
  const float bin_width = kPi / kHogBins;
  for (int y = 0; y < kN; ++y) {
    for (int x = 0; x < kN; ++x) {
      const float m = mag[y * kN + x];
      if (m == 0.0f) continue;
      // Position in bin units relative to bin 0's centre.
      const float t = ori[y * kN + x] / bin_width - 0.5f;
      const float ft = std::floor(t);
      const float w1 = t - ft;
      int b0 = static_cast<int>(ft);
      int b1 = b0 + 1;
      if (b0 < 0) b0 += kHogBins;
      if (b1 >= kHogBins) b1 -= kHogBins;
      float* h = out + ((y / c) * cells + (x / c)) * kHogBins;
      h[b0] += (1.0f - w1) * m;
      h[b1] += w1 * m;
    }
  }
  const float eps = kHogEps * static_cast<float>(c * c);
  for (int cell = 0; cell < cells * cells; ++cell) {
    float* h = out + cell * kHogBins;
    float ss = eps * eps;
    for (int b = 0; b < kHogBins; ++b) ss += h[b] * h[b];
    const float inv = 1.0f / std::sqrt(ss);
    for (int b = 0; b < kHogBins; ++b) h[b] *= inv;
  }
}

}  // namespace

void compute_multilevel_hog(const std::uint8_t* grey, float* scratch, float* out) {
  float* mag = scratch;
  float* ori = scratch + kN * kN;
  gradients(grey, mag, ori);
  for (int level = 0; level < kHogLevels; ++level) {
    const int c = kHogCellSizes[level];
    level_histograms(mag, ori, c, out);
    out += (kN / c) * (kN / c) * kHogBins;
  }
}

}  // namespace ubd
