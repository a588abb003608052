// NEON triangle filter: the two passes of simd/scalar/conv_tri.cpp, 4 columns at a time.
//
// Bit-exact with scalar: per output element the same taps in the same order, the same
// float weights and the same normalisation step (radius 1: 1/16 in the row pass and the
// [1 2 1] sum in the column pass; other radii: weighted sums, one multiply by the norm at
// the end; no fused multiply-add). The column pass keeps the running sum in a register instead of re-reading dst,
// which rounds identically. Border columns (reflected taps) are computed by the scalar
// formulas below, row tails element by element.
//
// Deviation in the memory schedule only: instead of row-filtering the whole plane into
// scratch and then filtering its columns (a full-size intermediate that falls out of the
// caches at 640x480), the row-filtered rows live in a ring of 2r + 1 rows of scratch and
// every output row is produced as soon as its rows are in. Every element sees the same
// operations, so the result is the same. In place (dst == src, same stride) stays safe:
// output row y is written after every source row up to y + r has been read.
#include "simd/neon/fp_contract_off.h"  // first: see there

#include <arm_neon.h>

#include "simd/neon/channel_kernels_neon.h"
#include "simd/scalar/channel_scalar.h"

namespace ubd::neon {
namespace {

constexpr int kMaxRadius = 64;  // row pointers of the column pass live on the stack

// Sample i of a length-n signal mirrored about both ends (as the scalar kernel).
inline int reflect(int i, int n) {
  while (i < 0 || i >= n) i = i < 0 ? -1 - i : 2 * n - 1 - i;
  return i;
}

// ---- one row of the row pass ----

void row_radius1(const float* s, float* o, int width) {
  constexpr float kCentre = 2, kNorm = 1.0f / 16;  // [1 2 1] twice, normalised once here
  const float32x4_t centre = vdupq_n_f32(kCentre), norm = vdupq_n_f32(kNorm);
  if (width == 1) {
    o[0] = kNorm * (s[0] + kCentre * s[0] + s[0]);
    return;
  }
  o[0] = kNorm * (s[0] + kCentre * s[0] + s[1]);
  int x = 1;
  for (; x + 4 <= width - 1; x += 4) {
    const float32x4_t sum = vaddq_f32(vaddq_f32(vld1q_f32(s + x - 1), vmulq_f32(centre, vld1q_f32(s + x))),
                                     vld1q_f32(s + x + 1));
    vst1q_f32(o + x, vmulq_f32(norm, sum));
  }
  for (; x < width - 1; ++x) o[x] = kNorm * (s[x - 1] + kCentre * s[x] + s[x + 1]);
  o[width - 1] = kNorm * (s[width - 2] + kCentre * s[width - 1] + s[width - 1]);
}

inline float row_tap_sum_reflected(const float* s, int x, int width, int r) {
  float acc = (r + 1) * s[x];
  for (int k = 1; k <= r; ++k) acc += (r + 1 - k) * (s[reflect(x - k, width)] + s[reflect(x + k, width)]);
  return acc;
}

void row_general(const float* s, float* o, int width, int r) {
  const int left_end = r < width ? r : width;
  const int right_begin = width - r > left_end ? width - r : left_end;
  const float32x4_t centre = vdupq_n_f32(static_cast<float>(r + 1));
  for (int x = 0; x < left_end; ++x) o[x] = row_tap_sum_reflected(s, x, width, r);
  int x = left_end;
  for (; x + 4 <= right_begin; x += 4) {
    float32x4_t acc = vmulq_f32(centre, vld1q_f32(s + x));
    for (int k = 1; k <= r; ++k) {
      const float32x4_t w = vdupq_n_f32(static_cast<float>(r + 1 - k));
      acc = vaddq_f32(acc, vmulq_f32(w, vaddq_f32(vld1q_f32(s + x - k), vld1q_f32(s + x + k))));
    }
    vst1q_f32(o + x, acc);
  }
  for (; x < right_begin; ++x) {
    float acc = (r + 1) * s[x];
    for (int k = 1; k <= r; ++k) acc += (r + 1 - k) * (s[x - k] + s[x + k]);
    o[x] = acc;
  }
  for (x = right_begin; x < width; ++x) o[x] = row_tap_sum_reflected(s, x, width, r);
}

inline void filter_row(const float* s, float* o, int width, int r) {
  if (r == 1)
    row_radius1(s, o, width);
  else
    row_general(s, o, width, r);
}

// ---- one output row of the column pass; rows[k + r] = row-filtered row reflect(y + k) ----

void column_radius1(const float* up, const float* mid, const float* down, float* o, int width) {
  constexpr float kCentre = 2;
  const float32x4_t centre = vdupq_n_f32(kCentre);
  int x = 0;
  for (; x + 4 <= width; x += 4)
    vst1q_f32(o + x, vaddq_f32(vaddq_f32(vld1q_f32(up + x), vmulq_f32(centre, vld1q_f32(mid + x))),
                                          vld1q_f32(down + x)));
  for (; x < width; ++x) o[x] = up[x] + kCentre * mid[x] + down[x];
}

void column_general(const float* const* rows, float* o, int width, int r) {
  const float norm = 1.0f / static_cast<float>((r + 1) * (r + 1) * (r + 1) * (r + 1));
  const float32x4_t vnorm = vdupq_n_f32(norm), centre = vdupq_n_f32(static_cast<float>(r + 1));
  const float* mid = rows[r];
  int x = 0;
  for (; x + 4 <= width; x += 4) {
    float32x4_t acc = vmulq_f32(centre, vld1q_f32(mid + x));
    for (int k = 1; k <= r; ++k) {
      const float32x4_t w = vdupq_n_f32(static_cast<float>(r + 1 - k));
      acc = vaddq_f32(acc, vmulq_f32(w, vaddq_f32(vld1q_f32(rows[r - k] + x), vld1q_f32(rows[r + k] + x))));
    }
    vst1q_f32(o + x, vmulq_f32(acc, vnorm));
  }
  for (; x < width; ++x) {
    float acc = (r + 1) * mid[x];
    for (int k = 1; k <= r; ++k) acc += static_cast<float>(r + 1 - k) * (rows[r - k][x] + rows[r + k][x]);
    o[x] = acc * norm;
  }
}

// Output row y from row-filtered rows found by row_of(j) (j in [0, height)).
template <class RowOf>
void column_row(RowOf row_of, float* o, int width, int height, int y, int r) {
  if (r == 1) {
    column_radius1(row_of(y > 0 ? y - 1 : 0), row_of(y), row_of(y < height - 1 ? y + 1 : height - 1), o, width);
    return;
  }
  const float* rows[2 * kMaxRadius + 1];
  for (int k = -r; k <= r; ++k) rows[k + r] = row_of(reflect(y + k, height));
  column_general(rows, o, width, r);
}

}  // namespace

void conv_tri(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width,
              int height, int radius, float* scratch) {
  if (radius <= 0 || radius > kMaxRadius) {
    scalar::conv_tri(src, src_stride, dst, dst_stride, width, height, radius, scratch);
    return;
  }
  const int r = radius, span = 2 * r + 1;
  const std::ptrdiff_t w = width;
  const bool ring = span <= height && !(src == dst && src_stride != dst_stride);
  if (!ring) {  // small planes (or an odd aliasing): the scalar schedule, full-size scratch
    for (int y = 0; y < height; ++y) filter_row(src + y * src_stride, scratch + y * w, width, r);
    for (int y = 0; y < height; ++y)
      column_row([&](int j) { return scratch + j * w; }, dst + y * dst_stride, width, height, y, r);
    return;
  }
  auto ring_row = [&](int j) { return scratch + (j % span) * w; };
  int filtered = 0;  // rows [0, filtered) are row-filtered; the last `span` of them are in the ring
  for (int y = 0; y < height; ++y) {
    const int need = y + r + 1 < height ? y + r + 1 : height;
    for (; filtered < need; ++filtered) filter_row(src + filtered * src_stride, ring_row(filtered), width, r);
    column_row(ring_row, dst + y * dst_stride, width, height, y, r);
  }
}

}  // namespace ubd::neon
