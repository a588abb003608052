// NEON orientation histograms for bin = 4 (the engine's shrink) and 2..16 orientations:
// 4 cells at a time, one cell per lane (vld4q_f32 de-interleaves "pixel j of 4 cells");
// other bin sizes go to scalar.
//
// Bit-exact with scalar: per pixel the same quantisation (o = ori * n/pi, truncation,
// frac, wrap, m = mag * (1/bin/bin), m1 = frac * m, m - m1); every (cell, bin) accumulator
// receives the pixel contributions in the scalar order (rows of the cell top to bottom,
// pixels left to right). A pixel adds +0 to the bins it does not touch, which leaves any
// sum unchanged (an accumulator starts at +0 and can never become -0), so adding a
// masked vector to every bin equals the scalar's two scattered adds. (With 1 orientation
// both adds hit the same bin: scalar.)
#include "simd/neon/fp_contract_off.h"  // first: see there

#include <arm_neon.h>

#include "simd/neon/channel_kernels_neon.h"
#include "simd/scalar/channel_scalar.h"

namespace ubd::neon {
namespace {

constexpr float kPi = 3.14159265f;  // the reference's PI (float), as scalar
constexpr int kMaxOrients = 16;

template <int kFixed>
void hist_bin4(const float* mag, const float* ori, std::ptrdiff_t src_stride, int width, int height,
               int runtime_orients, float* hist, std::ptrdiff_t hist_stride, std::size_t hist_channel_stride) {
  constexpr int bin = 4;
  const int n = kFixed > 0 ? kFixed : runtime_orients;
  const int cells_w = width / bin, cells_h = height / bin;
  const float orient_scale = static_cast<float>(n) / kPi;
  const float s = static_cast<float>(bin);
  const float norm = 1 / s / s;
  const float32x4_t vscale = vdupq_n_f32(orient_scale), vnorm = vdupq_n_f32(norm);
  const int32x4_t vn = vdupq_n_s32(n), zero = vdupq_n_s32(0);
  for (int cy = 0; cy < cells_h; ++cy) {
    int cx = 0;
    for (; cx + 4 <= cells_w; cx += 4) {
      float32x4_t acc[kMaxOrients];
      for (int k = 0; k < n; ++k) acc[k] = vdupq_n_f32(0);
      for (int y = cy * bin; y < (cy + 1) * bin; ++y) {
        const float32x4x4_t m4 = vld4q_f32(mag + y * src_stride + cx * bin);
        const float32x4x4_t o4 = vld4q_f32(ori + y * src_stride + cx * bin);
        for (int j = 0; j < 4; ++j) {
          const float32x4_t o = vmulq_f32(o4.val[j], vscale);
          int32x4_t b0 = vcvtq_s32_f32(o);
          const float32x4_t frac = vsubq_f32(o, vcvtq_f32_s32(b0));
          b0 = vbslq_s32(vcgeq_s32(b0, vn), zero, b0);  // b0 >= n -> 0
          const float32x4_t m = vmulq_f32(m4.val[j], vnorm);
          const float32x4_t m1 = vmulq_f32(frac, m);
          const uint32x4_t m0_bits = vreinterpretq_u32_f32(vsubq_f32(m, m1));
          const uint32x4_t m1_bits = vreinterpretq_u32_f32(m1);
          // b1 = b0 + 1 wrapped, so "b1 == k" is "b0 == k - 1 (mod n)": one comparison per
          // bin serves both. Bin k gets m0 where b0 == k, else m1 where b1 == k, else +0.
          uint32x4_t in0_previous = vceqq_s32(b0, vdupq_n_s32(n - 1));
          for (int k = 0; k < n; ++k) {
            const uint32x4_t in0 = vceqq_s32(b0, vdupq_n_s32(k));
            const uint32x4_t add = vbslq_u32(in0, m0_bits, vandq_u32(in0_previous, m1_bits));
            acc[k] = vaddq_f32(acc[k], vreinterpretq_f32_u32(add));
            in0_previous = in0;
          }
        }
      }
      for (int k = 0; k < n; ++k) vst1q_f32(hist + k * hist_channel_stride + cy * hist_stride + cx, acc[k]);
    }
    // Remaining cells: one at a time, same order.
    for (; cx < cells_w; ++cx) {
      float* cell = hist + cy * hist_stride + cx;
      for (int k = 0; k < n; ++k) cell[k * hist_channel_stride] = 0;
      for (int y = cy * bin; y < (cy + 1) * bin; ++y)
        for (int x = cx * bin; x < (cx + 1) * bin; ++x) {
          const float o = ori[y * src_stride + x] * orient_scale;
          int b0 = static_cast<int>(o);
          const float frac = o - static_cast<float>(b0);
          if (b0 >= n) b0 = 0;
          int b1 = b0 + 1;
          if (b1 == n) b1 = 0;
          const float m = mag[y * src_stride + x] * norm;
          const float m1 = frac * m;
          cell[b0 * hist_channel_stride] += m - m1;
          cell[b1 * hist_channel_stride] += m1;
        }
    }
  }
}

}  // namespace

void grad_hist(const float* mag, const float* ori, std::ptrdiff_t src_stride, int width, int height, int bin,
               int orient_count, float* hist, std::ptrdiff_t hist_stride, std::size_t hist_channel_stride) {
  if (bin != 4 || orient_count < 2 || orient_count > kMaxOrients) {
    scalar::grad_hist(mag, ori, src_stride, width, height, bin, orient_count, hist, hist_stride, hist_channel_stride);
    return;
  }
  if (orient_count == 6)
    hist_bin4<6>(mag, ori, src_stride, width, height, 6, hist, hist_stride, hist_channel_stride);
  else
    hist_bin4<0>(mag, ori, src_stride, width, height, orient_count, hist, hist_stride, hist_channel_stride);
}

}  // namespace ubd::neon
