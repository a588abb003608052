// SSE4.1 triangle filter: both passes of simd/scalar/conv_tri.cpp, 4 columns at a time.
//
// Bit-exact with scalar: per output element the same taps in the same order, the same
// float weights and the same normalisation step (radius 1: 1/16 in the row pass and the
// [1 2 1] sum in the column pass; other radii: weighted sums, one multiply by the norm at
// the end). The column pass keeps the running sum in a register instead of re-reading dst,
// which rounds identically. Border columns (reflected taps) are computed by the scalar
// formulas below, row tails element by element.
#include "simd/sse41/fp_contract_off.h"  // first: see there

#include <smmintrin.h>

#include "simd/sse41/channel_kernels_sse41.h"
#include "simd/scalar/channel_scalar.h"

namespace ubd::sse41 {
namespace {

// Sample i of a length-n signal mirrored about both ends (as the scalar kernel).
inline int reflect(int i, int n) {
  while (i < 0 || i >= n) i = i < 0 ? -1 - i : 2 * n - 1 - i;
  return i;
}

void rows_radius1(const float* src, std::ptrdiff_t src_stride, float* t, int width, int height) {
  constexpr float kCentre = 2, kNorm = 1.0f / 16;
  const __m128 centre = _mm_set1_ps(kCentre), norm = _mm_set1_ps(kNorm);
  for (int y = 0; y < height; ++y) {
    const float* s = src + y * src_stride;
    float* o = t + static_cast<std::ptrdiff_t>(y) * width;
    if (width == 1) {
      o[0] = kNorm * (s[0] + kCentre * s[0] + s[0]);
      continue;
    }
    o[0] = kNorm * (s[0] + kCentre * s[0] + s[1]);
    int x = 1;
    for (; x + 4 <= width - 1; x += 4) {
      const __m128 sum = _mm_add_ps(_mm_add_ps(_mm_loadu_ps(s + x - 1), _mm_mul_ps(centre, _mm_loadu_ps(s + x))),
                                       _mm_loadu_ps(s + x + 1));
      _mm_storeu_ps(o + x, _mm_mul_ps(norm, sum));
    }
    for (; x < width - 1; ++x) o[x] = kNorm * (s[x - 1] + kCentre * s[x] + s[x + 1]);
    o[width - 1] = kNorm * (s[width - 2] + kCentre * s[width - 1] + s[width - 1]);
  }
}

void columns_radius1(const float* t, float* dst, std::ptrdiff_t dst_stride, int width, int height) {
  constexpr float kCentre = 2;
  const __m128 centre = _mm_set1_ps(kCentre);
  for (int y = 0; y < height; ++y) {
    const float* up = t + static_cast<std::ptrdiff_t>(y > 0 ? y - 1 : 0) * width;
    const float* mid = t + static_cast<std::ptrdiff_t>(y) * width;
    const float* down = t + static_cast<std::ptrdiff_t>(y < height - 1 ? y + 1 : height - 1) * width;
    float* o = dst + y * dst_stride;
    int x = 0;
    for (; x + 4 <= width; x += 4)
      _mm_storeu_ps(o + x, _mm_add_ps(_mm_add_ps(_mm_loadu_ps(up + x), _mm_mul_ps(centre, _mm_loadu_ps(mid + x))),
                                            _mm_loadu_ps(down + x)));
    for (; x < width; ++x) o[x] = up[x] + kCentre * mid[x] + down[x];
  }
}

inline float row_tap_sum_reflected(const float* s, int x, int width, int r) {
  float acc = (r + 1) * s[x];
  for (int k = 1; k <= r; ++k) acc += (r + 1 - k) * (s[reflect(x - k, width)] + s[reflect(x + k, width)]);
  return acc;
}

void rows_general(const float* src, std::ptrdiff_t src_stride, float* t, int width, int height, int r) {
  const int left_end = r < width ? r : width;
  const int right_begin = width - r > left_end ? width - r : left_end;
  const __m128 centre = _mm_set1_ps(static_cast<float>(r + 1));
  for (int y = 0; y < height; ++y) {
    const float* s = src + y * src_stride;
    float* o = t + static_cast<std::ptrdiff_t>(y) * width;
    for (int x = 0; x < left_end; ++x) o[x] = row_tap_sum_reflected(s, x, width, r);
    int x = left_end;
    for (; x + 4 <= right_begin; x += 4) {
      __m128 acc = _mm_mul_ps(centre, _mm_loadu_ps(s + x));
      for (int k = 1; k <= r; ++k) {
        const __m128 w = _mm_set1_ps(static_cast<float>(r + 1 - k));
        acc = _mm_add_ps(acc, _mm_mul_ps(w, _mm_add_ps(_mm_loadu_ps(s + x - k), _mm_loadu_ps(s + x + k))));
      }
      _mm_storeu_ps(o + x, acc);
    }
    for (; x < right_begin; ++x) {
      float acc = (r + 1) * s[x];
      for (int k = 1; k <= r; ++k) acc += (r + 1 - k) * (s[x - k] + s[x + k]);
      o[x] = acc;
    }
    for (x = right_begin; x < width; ++x) o[x] = row_tap_sum_reflected(s, x, width, r);
  }
}

void columns_general(const float* t, float* dst, std::ptrdiff_t dst_stride, int width, int height, int r) {
  const float norm = 1.0f / static_cast<float>((r + 1) * (r + 1) * (r + 1) * (r + 1));
  const __m128 vnorm = _mm_set1_ps(norm), centre = _mm_set1_ps(static_cast<float>(r + 1));
  constexpr int kMaxRadius = 64;  // row pointers kept on the stack; larger radii: scalar rows
  const float* up[kMaxRadius + 1];
  const float* down[kMaxRadius + 1];
  for (int y = 0; y < height; ++y) {
    float* o = dst + y * dst_stride;
    const float* mid = t + static_cast<std::ptrdiff_t>(y) * width;
    int x = 0;
    if (r <= kMaxRadius) {
      for (int k = 1; k <= r; ++k) {
        up[k] = t + static_cast<std::ptrdiff_t>(reflect(y - k, height)) * width;
        down[k] = t + static_cast<std::ptrdiff_t>(reflect(y + k, height)) * width;
      }
      for (; x + 4 <= width; x += 4) {
        __m128 acc = _mm_mul_ps(centre, _mm_loadu_ps(mid + x));
        for (int k = 1; k <= r; ++k) {
          const __m128 w = _mm_set1_ps(static_cast<float>(r + 1 - k));
          acc = _mm_add_ps(acc, _mm_mul_ps(w, _mm_add_ps(_mm_loadu_ps(up[k] + x), _mm_loadu_ps(down[k] + x))));
        }
        _mm_storeu_ps(o + x, _mm_mul_ps(acc, vnorm));
      }
    }
    for (; x < width; ++x) {
      float acc = (r + 1) * mid[x];
      for (int k = 1; k <= r; ++k) {
        const float w = static_cast<float>(r + 1 - k);
        acc += w * (t[static_cast<std::ptrdiff_t>(reflect(y - k, height)) * width + x] +
                    t[static_cast<std::ptrdiff_t>(reflect(y + k, height)) * width + x]);
      }
      o[x] = acc * norm;
    }
  }
}

}  // namespace

void conv_tri(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width,
              int height, int radius, float* scratch) {
  if (radius <= 0) {
    scalar::conv_tri(src, src_stride, dst, dst_stride, width, height, radius, scratch);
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

}  // namespace ubd::sse41
