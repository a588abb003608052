// The scalar channel kernels: the specification of every entry of ChannelKernels
// (simd/channel_kernels.h), one file per kernel in this directory.
//
// Besides the whole-plane kernels, the per-pixel kernels export "span" versions working on
// one row and an x-range [x_begin, x_end): a vector kernel handles the bulk of a row and
// calls the span for the scalar tail (and the borders), so both paths share one definition.
#pragma once

#include <cstddef>
#include <cstdint>

#include "simd/channel_kernels.h"

namespace ubd::scalar {

// ---- whole-plane kernels (the ChannelKernels entries) ----
void luv(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height, float* l,
         float* u, float* v, std::ptrdiff_t dst_stride);
void gray(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height, float* dst,
          std::ptrdiff_t dst_stride);
void conv_tri(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width, int height,
              int radius, float* scratch);
void grad_mag(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height, float* mag,
              float* ori, std::ptrdiff_t dst_stride);
void grad_mag_band(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int rows,
                   bool row_above, bool row_below, float* mag, float* ori, std::ptrdiff_t dst_stride);
void grad_mag_band_acos_index(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width,
                              int rows, bool row_above, bool row_below, float* mag, std::int32_t* acos_index,
                              std::ptrdiff_t dst_stride);
void grad_mag_norm(float* mag, const float* smooth, std::ptrdiff_t stride, int width, int height, float norm_const);
void grad_hist(const float* mag, const float* ori, std::ptrdiff_t src_stride, int width, int height, int bin,
               int orient_count, float* hist, std::ptrdiff_t hist_stride, std::size_t hist_channel_stride);
void grad_hist_acos_index(const float* mag, const std::int32_t* acos_index, std::ptrdiff_t src_stride, int width,
                          int height, int bin, int orient_count, float* hist, std::ptrdiff_t hist_stride,
                          std::size_t hist_channel_stride);
void lbp(const float* gray, std::ptrdiff_t src_stride, int width, int height, float* dst, std::ptrdiff_t dst_stride);
void aggregate(const float* src, std::ptrdiff_t src_stride, int cells_w, int cells_h, int shrink, float multiplier,
               float* dst, std::ptrdiff_t dst_stride);
void resample(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, const ResampleAxis& x,
              const ResampleAxis& y, float ratio, float* scratch);
void multiply(float* data, std::ptrdiff_t stride, int width, int height, float factor);
void resample_smooth(const float* const* src, std::ptrdiff_t src_stride, float* const* dst, std::ptrdiff_t dst_stride,
                     int planes, const ResampleAxis& x, const ResampleAxis& y, const float* ratio, int radius,
                     float* resample_scratch, float* smooth_scratch);

// The reference's LUV for images whose pixel count is not a multiple of 4: it then skips its
// SSE path and divides exactly, ((X + 15Y) + 3Z + 1e-35). Only the engine's fallback for
// such frames (ChannelComputer::convert); not a table entry.
void luv_exact_division(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height,
                        float* l, float* u, float* v, std::ptrdiff_t dst_stride);

// ---- spans: one row, pixels [x_begin, x_end) ----
// `row` points at pixel 0 of the input row; outputs point at element 0 of the output rows.
void luv_span(const std::uint8_t* row, PixelLayout layout, int x_begin, int x_end, float* l, float* u, float* v);
void luv_exact_division_span(const std::uint8_t* row, PixelLayout layout, int x_begin, int x_end, float* l, float* u,
                             float* v);
void gray_span(const std::uint8_t* row, PixelLayout layout, int x_begin, int x_end, float* dst);
// Row y of grad_mag_band (a whole plane: rows = height, no neighbour rows; borders included
// when the range touches them). ori_row may be null.
void grad_mag_span(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int rows,
                   bool row_above, bool row_below, int y, int x_begin, int x_end, float* mag_row, float* ori_row);
// A vector grad_mag pass may leave the acos-table indices (int bits) of a row in its
// orientation row and look the angles up afterwards with plain loads (faster than vector
// gathers): ori_row[x] = grad_acos_table()[index], for x in [x_begin, x_end).
void grad_mag_angles_from_indices(float* ori_row, int x_begin, int x_end);
// Row y of lbp.
void lbp_span(const float* gray, std::ptrdiff_t src_stride, int width, int height, int y, int x_begin, int x_end,
              float* dst_row);

// ---- portable arithmetic (simd/arithmetic.h): the kernels whose reference form uses the
// reference's approximate reciprocal / rsqrt, with correctly rounded division and square root
// instead (the definitions sit beside the reference forms, simd/channels/color/luv_scalar.cpp,
// simd/channels/gradient/grad_mag_scalar.cpp, simd/channels/gradient/grad_mag_norm_scalar.cpp). Every other kernel is
// the same in both arithmetics; each has its reference form's signature. ----
namespace portable {
decltype(scalar::luv) luv;
decltype(scalar::grad_mag) grad_mag;
decltype(scalar::grad_mag_band) grad_mag_band;
decltype(scalar::grad_mag_band_acos_index) grad_mag_band_acos_index;
decltype(scalar::grad_mag_norm) grad_mag_norm;
decltype(scalar::luv_span) luv_span;
decltype(scalar::grad_mag_span) grad_mag_span;
}  // namespace portable

}  // namespace ubd::scalar
