// SSE4.1 orientation histograms for bin = 4 (the engine's shrink) and 2..16 orientations:
// 4 cells at a time, one cell per lane (a 4 x 4 transpose turns 4 cells of a row into
// "pixel j of cells 0..3"); other bin sizes go to scalar.
//
// Bit-exact with scalar: per pixel the same quantisation (o = ori * n/pi, truncation,
// frac, wrap, m = mag * (1/bin/bin), m1 = frac * m, m - m1); every (cell, bin) accumulator
// receives the pixel contributions in the scalar order (rows of the cell top to bottom,
// pixels left to right). A pixel adds +0 to the bins it does not touch, which leaves any
// sum unchanged (an accumulator starts at +0 and can never become -0), so adding a
// masked vector to every bin equals the scalar's two scattered adds. (With 1 orientation
// both adds hit the same bin: scalar.)
#include "simd/sse41/fp_contract_off.h"  // first: see there

#include <smmintrin.h>

#include "simd/sse41/channel_kernels_sse41.h"
#include "simd/sse41/transpose4.h"
#include "simd/scalar/channel_scalar.h"

namespace ubd::sse41 {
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
  const __m128 vscale = _mm_set1_ps(orient_scale), vnorm = _mm_set1_ps(norm);
  const __m128i last_bin = _mm_set1_epi32(n - 1);
  for (int cy = 0; cy < cells_h; ++cy) {
    int cx = 0;
    for (; cx + 4 <= cells_w; cx += 4) {
      __m128 acc[kMaxOrients];
      for (int k = 0; k < n; ++k) acc[k] = _mm_setzero_ps();
      for (int y = cy * bin; y < (cy + 1) * bin; ++y) {
        __m128 m4[4], o4[4];
        load_cells_transposed(mag + y * src_stride + cx * bin, m4);
        load_cells_transposed(ori + y * src_stride + cx * bin, o4);
        for (int j = 0; j < 4; ++j) {
          const __m128 o = _mm_mul_ps(o4[j], vscale);
          __m128i b0 = _mm_cvttps_epi32(o);
          const __m128 frac = _mm_sub_ps(o, _mm_cvtepi32_ps(b0));
          b0 = _mm_andnot_si128(_mm_cmpgt_epi32(b0, last_bin), b0);  // b0 >= n -> 0
          const __m128 m = _mm_mul_ps(m4[j], vnorm);
          const __m128 m1 = _mm_mul_ps(frac, m);
          const __m128 m0 = _mm_sub_ps(m, m1);
          // b1 = b0 + 1 wrapped, so "b1 == k" is "b0 == k - 1 (mod n)": one comparison per
          // bin serves both. Bin k gets m0 where b0 == k, else m1 where b1 == k, else +0.
          __m128 in0_previous = _mm_castsi128_ps(_mm_cmpeq_epi32(b0, last_bin));
          for (int k = 0; k < n; ++k) {
            const __m128 in0 = _mm_castsi128_ps(_mm_cmpeq_epi32(b0, _mm_set1_epi32(k)));
            acc[k] = _mm_add_ps(acc[k], _mm_blendv_ps(_mm_and_ps(in0_previous, m1), m0, in0));
            in0_previous = in0;
          }
        }
      }
      for (int k = 0; k < n; ++k) _mm_storeu_ps(hist + k * hist_channel_stride + cy * hist_stride + cx, acc[k]);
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

}  // namespace ubd::sse41
