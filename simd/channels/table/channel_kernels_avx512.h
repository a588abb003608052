// The AVX-512 channel kernels: only those measured faster than their AVX2 versions (on AMD
// Zen 5; cores that split 512-bit operations in halves, like Zen 4, gain only where 16 lanes
// save instructions). The AVX-512 table (channel_table_avx512.cpp) takes the one other entry,
// multiply, from AVX2, and some of these kernels hand calls to their AVX2 twins: resample
// gives x-only exact halving and axes its permute plan refuses to avx2::resample. Same
// contracts as the entries of simd/channel_kernels.h, bit-exact with the scalar reference.
#pragma once

#include "simd/channel_kernels.h"

namespace ubd::avx512 {

void luv(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height, float* l,
         float* u, float* v, std::ptrdiff_t dst_stride);
void gray(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height, float* dst,
          std::ptrdiff_t dst_stride);
void grad_mag(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height,
              float* mag, float* ori, std::ptrdiff_t dst_stride);
void grad_mag_band(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int rows,
                   bool row_above, bool row_below, float* mag, float* ori, std::ptrdiff_t dst_stride);
void grad_mag_band_acos_index(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width,
                              int rows, bool row_above, bool row_below, float* mag, std::int32_t* acos_index,
                              std::ptrdiff_t dst_stride);
void grad_mag_norm(float* mag, const float* smooth, std::ptrdiff_t stride, int width, int height, float norm_const);
void conv_tri(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width,
              int height, int radius, float* scratch);
void grad_hist(const float* mag, const float* ori, std::ptrdiff_t src_stride, int width, int height, int bin,
               int orient_count, float* hist, std::ptrdiff_t hist_stride, std::size_t hist_channel_stride);
void grad_hist_acos_index(const float* mag, const std::int32_t* acos_index, std::ptrdiff_t src_stride, int width,
                          int height, int bin, int orient_count, float* hist, std::ptrdiff_t hist_stride,
                          std::size_t hist_channel_stride);
void lbp(const float* gray, std::ptrdiff_t src_stride, int width, int height, float* dst,
         std::ptrdiff_t dst_stride);
void aggregate(const float* src, std::ptrdiff_t src_stride, int cells_w, int cells_h, int shrink,
               float multiplier, float* dst, std::ptrdiff_t dst_stride);
void resample(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride,
              const ResampleAxis& x, const ResampleAxis& y, float ratio, float* scratch);
void resample_smooth(const float* const* src, std::ptrdiff_t src_stride, float* const* dst, std::ptrdiff_t dst_stride,
                     int planes, const ResampleAxis& x, const ResampleAxis& y, const float* ratio, int radius,
                     float* resample_scratch, float* smooth_scratch);

// Portable arithmetic (simd/arithmetic.h): bit-exact with scalar::portable's kernels.
namespace portable {
void luv(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height, float* l,
         float* u, float* v, std::ptrdiff_t dst_stride);
void grad_mag(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height,
              float* mag, float* ori, std::ptrdiff_t dst_stride);
void grad_mag_band(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int rows,
                   bool row_above, bool row_below, float* mag, float* ori, std::ptrdiff_t dst_stride);
void grad_mag_band_acos_index(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width,
                              int rows, bool row_above, bool row_below, float* mag, std::int32_t* acos_index,
                              std::ptrdiff_t dst_stride);
void grad_mag_norm(float* mag, const float* smooth, std::ptrdiff_t stride, int width, int height,
                   float norm_const);
}  // namespace portable

}  // namespace ubd::avx512
