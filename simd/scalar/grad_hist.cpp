// Orientation histograms over bin x bin cells (the toolbox's gradHist with softBin = 0:
// linear interpolation between orientation bins, none between cells).
//
// Per pixel (gradQuantize): o = ori * n / pi, b0 = (int)o (truncation), f = o - b0;
// b0 wraps to 0 when it reaches n, b1 = b0 + 1 wraps to 0 at n; with m = mag / bin^2 the
// pixel adds m - f*m to bin b0 and f*m to bin b1 of its cell.
#include "simd/scalar/exact_float.h"  // first: no FMA contraction (see there)

#include "simd/scalar/channel_scalar.h"

namespace ubd::scalar {

void grad_hist(const float* mag, const float* ori, std::ptrdiff_t src_stride, int width, int height, int bin,
               int orient_count, float* hist, std::ptrdiff_t hist_stride, std::size_t hist_channel_stride) {
  constexpr float kPi = 3.14159265f;  // the reference's PI (float)
  const int cells_w = width / bin, cells_h = height / bin;
  const int used_w = cells_w * bin;
  const float orient_scale = static_cast<float>(orient_count) / kPi;
  const float s = static_cast<float>(bin);
  const float norm = 1 / s / s;
  for (int cy = 0; cy < cells_h; ++cy) {
    for (int k = 0; k < orient_count; ++k) {
      float* h = hist + k * hist_channel_stride + cy * hist_stride;
      for (int cx = 0; cx < cells_w; ++cx) h[cx] = 0;
    }
    float* cell_row = hist + cy * hist_stride;
    for (int y = cy * bin; y < (cy + 1) * bin; ++y) {
      const float* m_row = mag + y * src_stride;
      const float* o_row = ori + y * src_stride;
      for (int x = 0; x < used_w; ++x) {
        const float o = o_row[x] * orient_scale;
        int b0 = static_cast<int>(o);
        const float frac = o - static_cast<float>(b0);
        if (b0 >= orient_count) b0 = 0;
        int b1 = b0 + 1;
        if (b1 == orient_count) b1 = 0;
        const float m = m_row[x] * norm;
        const float m1 = frac * m;
        const int cx = x / bin;
        cell_row[b0 * hist_channel_stride + cx] += m - m1;
        cell_row[b1 * hist_channel_stride + cx] += m1;
      }
    }
  }
}

}  // namespace ubd::scalar
