// Triangle filter (the toolbox's convTri): a separable [1 2 .. r+1 .. 2 1] kernel,
// normalised by (r+1)^2 per pass, with symmetric borders (x[-1] = x[0], x[-2] = x[1], ...).
//
// Pass 1 filters every row into `scratch`, pass 2 filters the columns of scratch into dst,
// so dst may be src. Radius 1 keeps the reference's operation order (normalise in the row
// pass, [1 2 1] sum in the column pass) so that it matches convTri1 to the last bit; larger
// radii sum the weighted taps directly (the reference's running sums differ by rounding).
#include "simd/scalar/exact_float.h"  // first: no FMA contraction (see there)

#include "simd/scalar/channel_scalar.h"

namespace ubd::scalar {
namespace {

// Index of sample i of a length-n signal mirrored about both ends (repeatedly, so that any
// radius works on any size).
inline int reflect(int i, int n) {
  while (i < 0 || i >= n) i = i < 0 ? -1 - i : 2 * n - 1 - i;
  return i;
}

void rows_radius1(const float* src, std::ptrdiff_t src_stride, float* t, int width, int height) {
  constexpr float kCentre = 2, kNorm = 1.0f / 16;  // [1 2 1] twice, normalised once here
  for (int y = 0; y < height; ++y) {
    const float* s = src + y * src_stride;
    float* o = t + static_cast<std::ptrdiff_t>(y) * width;
    if (width == 1) {
      o[0] = kNorm * (s[0] + kCentre * s[0] + s[0]);
      continue;
    }
    o[0] = kNorm * (s[0] + kCentre * s[0] + s[1]);
    for (int x = 1; x < width - 1; ++x) o[x] = kNorm * (s[x - 1] + kCentre * s[x] + s[x + 1]);
    o[width - 1] = kNorm * (s[width - 2] + kCentre * s[width - 1] + s[width - 1]);
  }
}

void columns_radius1(const float* t, float* dst, std::ptrdiff_t dst_stride, int width, int height) {
  constexpr float kCentre = 2;
  for (int y = 0; y < height; ++y) {
    const float* up = t + static_cast<std::ptrdiff_t>(y > 0 ? y - 1 : 0) * width;
    const float* mid = t + static_cast<std::ptrdiff_t>(y) * width;
    const float* down = t + static_cast<std::ptrdiff_t>(y < height - 1 ? y + 1 : height - 1) * width;
    float* o = dst + y * dst_stride;
    for (int x = 0; x < width; ++x) o[x] = up[x] + kCentre * mid[x] + down[x];
  }
}

inline float row_tap_sum_reflected(const float* s, int x, int width, int r) {
  float acc = (r + 1) * s[x];
  for (int k = 1; k <= r; ++k) acc += (r + 1 - k) * (s[reflect(x - k, width)] + s[reflect(x + k, width)]);
  return acc;
}

void rows_general(const float* src, std::ptrdiff_t src_stride, float* t, int width, int height, int r) {
  // [0, left_end) and [right_begin, width) need reflected taps, the interior does not.
  const int left_end = r < width ? r : width;
  const int right_begin = width - r > left_end ? width - r : left_end;
  for (int y = 0; y < height; ++y) {
    const float* s = src + y * src_stride;
    float* o = t + static_cast<std::ptrdiff_t>(y) * width;
    for (int x = 0; x < left_end; ++x) o[x] = row_tap_sum_reflected(s, x, width, r);
    for (int x = left_end; x < right_begin; ++x) {
      float acc = (r + 1) * s[x];
      for (int k = 1; k <= r; ++k) acc += (r + 1 - k) * (s[x - k] + s[x + k]);
      o[x] = acc;
    }
    for (int x = right_begin; x < width; ++x) o[x] = row_tap_sum_reflected(s, x, width, r);
  }
}

void columns_general(const float* t, float* dst, std::ptrdiff_t dst_stride, int width, int height, int r) {
  const float norm = 1.0f / static_cast<float>((r + 1) * (r + 1) * (r + 1) * (r + 1));
  for (int y = 0; y < height; ++y) {
    float* o = dst + y * dst_stride;
    const float* mid = t + static_cast<std::ptrdiff_t>(y) * width;
    for (int x = 0; x < width; ++x) o[x] = (r + 1) * mid[x];
    for (int k = 1; k <= r; ++k) {
      const float w = static_cast<float>(r + 1 - k);
      const float* up = t + static_cast<std::ptrdiff_t>(reflect(y - k, height)) * width;
      const float* down = t + static_cast<std::ptrdiff_t>(reflect(y + k, height)) * width;
      for (int x = 0; x < width; ++x) o[x] += w * (up[x] + down[x]);
    }
    for (int x = 0; x < width; ++x) o[x] *= norm;
  }
}

}  // namespace

void conv_tri(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width,
              int height, int radius, float* scratch) {
  if (radius <= 0) {  // identity (copy when not in place)
    if (src == dst && src_stride == dst_stride) return;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) dst[y * dst_stride + x] = src[y * src_stride + x];
    return;
  }
  if (radius == 1) {
    rows_radius1(src, src_stride, scratch, width, height);
    columns_radius1(scratch, dst, dst_stride, width, height);
    return;
  }
  rows_general(src, src_stride, scratch, width, height, radius);
  columns_general(scratch, dst, dst_stride, width, height, radius);
}

}  // namespace ubd::scalar
