// Gradient magnitude and orientation (the toolbox's gradMag, colour rule "max over channels").
//
// Gx = (I[x+1] - I[x-1]) / 2 inside, I[1] - I[0] and I[w-1] - I[w-2] at the borders (0 for a
// one-pixel-wide plane); Gy likewise along columns. Each pixel keeps the (Gx, Gy) of the
// plane with the largest Gx^2 + Gy^2, the first plane on ties. As in the reference,
// q = min(rsqrt(Gx^2 + Gy^2), 1e10) with its approximate rsqrt (reference_rsqrt), the
// magnitude is its approximate reciprocal of q (so a flat pixel gets 1e-10), and the
// orientation comes from the toolbox's acos table at index (int)(Gx * q * 10000), negated
// when Gy is negative, which folds the angle into [0, pi).
#include <cmath>

#include "simd/scalar/channel_scalar.h"

namespace ubd {
namespace {

constexpr float kPi = 3.14159265f;  // the reference's PI (float)
constexpr float kMaxInverseMagnitude = 1e10f;  // 1/|G| clamp: flat pixels get |G| = 1e-10

struct AcosTable {
  float value[2 * kAcosTableSpan];
  AcosTable() {
    float* centre = value + kAcosTableSpan;
    for (int i = -kAcosTableSpan; i < -kAcosTableSteps; ++i) centre[i] = kPi;
    for (int i = -kAcosTableSteps; i < kAcosTableSteps; ++i)
      centre[i] = std::acos(static_cast<float>(i) / static_cast<float>(kAcosTableSteps));
    for (int i = kAcosTableSteps; i < kAcosTableSpan; ++i) centre[i] = 0;
    // Keep the orientation strictly below pi so that it never lands on the wrapped bin.
    for (int i = -kAcosTableSpan; i < kAcosTableSteps / 10; ++i)
      if (centre[i] > kPi - 1e-6f) centre[i] = kPi - 1e-6f;
  }
};

}  // namespace

const float* grad_acos_table() {
  static const AcosTable table;  // built once, no heap
  return table.value + kAcosTableSpan;
}

namespace scalar {

void grad_mag_span(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height,
                   int y, int x_begin, int x_end, float* mag_row, float* ori_row) {
  // Row offsets and scale of the vertical difference for this row.
  const std::ptrdiff_t up = y > 0 ? -src_stride : 0;
  const std::ptrdiff_t down = y < height - 1 ? src_stride : 0;
  const float gy_scale = height == 1 ? 0.0f : (y > 0 && y < height - 1) ? 0.5f : 1.0f;
  const float* acos_table = grad_acos_table();
  const std::ptrdiff_t row = y * src_stride;
  for (int x = x_begin; x < x_end; ++x) {
    const int left = x > 0 ? -1 : 0;
    const int right = x < width - 1 ? 1 : 0;
    const float gx_scale = width == 1 ? 0.0f : (x > 0 && x < width - 1) ? 0.5f : 1.0f;
    float best_gx = 0, best_gy = 0, best_m2 = 0;
    for (int c = 0; c < plane_count; ++c) {
      const float* p = planes[c] + row + x;
      const float gx = (p[right] - p[left]) * gx_scale;
      const float gy = (p[down] - p[up]) * gy_scale;
      const float m2 = gx * gx + gy * gy;
      if (c == 0 || m2 > best_m2) {
        best_m2 = m2;
        best_gx = gx;
        best_gy = gy;
      }
    }
    float inv = reference_rsqrt(best_m2);
    if (!(inv < kMaxInverseMagnitude)) inv = kMaxInverseMagnitude;  // also catches inf
    mag_row[x] = reference_rcp(inv);
    if (ori_row != nullptr) {
      float c = best_gx * inv * static_cast<float>(kAcosTableSteps);
      if (std::signbit(best_gy)) c = -c;
      ori_row[x] = acos_table[static_cast<int>(c)];
    }
  }
}

void grad_mag(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height,
              float* mag, float* ori, std::ptrdiff_t dst_stride) {
  for (int y = 0; y < height; ++y) {
    const std::ptrdiff_t o = y * dst_stride;
    grad_mag_span(planes, plane_count, src_stride, width, height, y, 0, width, mag + o,
                  ori != nullptr ? ori + o : nullptr);
  }
}

}  // namespace scalar
}  // namespace ubd
