// Orientation histograms over bin x bin cells (the toolbox's gradHist with softBin = 0:
// linear interpolation between orientation bins, none between cells). The per-pixel rule is
// simd/channels/histogram/grad_hist_pixel.h; the acos-index form looks the angle up in grad_acos_table() first.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/histogram/grad_hist_pixel.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::scalar {
namespace {

// angle_at(offset) is the orientation of the pixel at element offset of the planes.
template <class AngleAt>
void hist(const float* mag, AngleAt angle_at, std::ptrdiff_t src_stride, int width, int height, int bin,
          int orient_count, float* hist, std::ptrdiff_t hist_stride, std::size_t hist_channel_stride) {
  const grad_hist_pixel::Quantiser q(orient_count, bin);
  const int cells_w = width / bin, cells_h = height / bin;
  const int used_w = cells_w * bin;
  for (int cy = 0; cy < cells_h; ++cy) {
    for (int k = 0; k < orient_count; ++k) {
      float* h = hist + k * hist_channel_stride + cy * hist_stride;
      for (int cx = 0; cx < cells_w; ++cx) h[cx] = 0;
    }
    float* cell_row = hist + cy * hist_stride;
    for (int y = cy * bin; y < (cy + 1) * bin; ++y) {
      const std::ptrdiff_t row = y * src_stride;
      for (int x = 0; x < used_w; ++x) q.add(angle_at(row + x), mag[row + x], cell_row + x / bin, hist_channel_stride);
    }
  }
}

}  // namespace

void grad_hist(const float* mag, const float* ori, std::ptrdiff_t src_stride, int width, int height, int bin,
               int orient_count, float* hist_out, std::ptrdiff_t hist_stride, std::size_t hist_channel_stride) {
  hist(
      mag, [ori](std::ptrdiff_t i) { return ori[i]; }, src_stride, width, height, bin, orient_count, hist_out,
      hist_stride, hist_channel_stride);
}

void grad_hist_acos_index(const float* mag, const std::int32_t* acos_index, std::ptrdiff_t src_stride, int width,
                          int height, int bin, int orient_count, float* hist_out, std::ptrdiff_t hist_stride,
                          std::size_t hist_channel_stride) {
  const float* acos_table = grad_acos_table();
  hist(
      mag, [acos_index, acos_table](std::ptrdiff_t i) { return acos_table[acos_index[i]]; }, src_stride, width, height,
      bin, orient_count, hist_out, hist_stride, hist_channel_stride);
}

}  // namespace ubd::scalar
