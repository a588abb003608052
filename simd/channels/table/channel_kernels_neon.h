// The NEON channel kernels (one file each in this directory; AArch64 and ARMv7 NEON),
// entries of the NEON ChannelKernels table (channel_table_neon.cpp). Same contracts as
// simd/channel_kernels.h, bit-exact with the scalar reference
// (tests/unit/channel_kernels_isa_test.cpp).
#pragma once

#include "simd/channel_kernels.h"

namespace ubd::neon {

void luv(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height, float* l,
         float* u, float* v, std::ptrdiff_t dst_stride);
void gray(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height,
          float* dst, std::ptrdiff_t dst_stride);
void conv_tri(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width,
              int height, int radius, float* scratch);
void grad_mag(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height,
              float* mag, float* ori, std::ptrdiff_t dst_stride);
void grad_mag_band(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int rows,
                   bool row_above, bool row_below, float* mag, float* ori, std::ptrdiff_t dst_stride);
void grad_mag_band_acos_index(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width,
                              int rows, bool row_above, bool row_below, float* mag, std::int32_t* acos_index,
                              std::ptrdiff_t dst_stride);
void grad_mag_norm(float* mag, const float* smooth, std::ptrdiff_t stride, int width, int height,
                   float norm_const);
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
void multiply(float* data, std::ptrdiff_t stride, int width, int height, float factor);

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

}  // namespace ubd::neon
