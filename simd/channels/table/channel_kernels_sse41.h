// The SSE4.1 channel kernels that have schedules of their own (conv_tri, grad_mag, resample:
// simd/channels/<family>/<kernel>_sse41.cpp, simd/resample/), named entries of the SSE4.1 tables
// (channel_table_sse41.cpp); the other entries are family templates bound there. Same contracts
// as simd/channel_kernels.h and bit-exact with the scalar reference
// (tests/unit/channel_kernels_isa_test.cpp).
#pragma once

#include "simd/channel_kernels.h"

namespace ubd::sse41 {

void conv_tri(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width,
              int height, int radius, float* scratch);
void grad_mag(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height,
              float* mag, float* ori, std::ptrdiff_t dst_stride);
void grad_mag_band(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int rows,
                   bool row_above, bool row_below, float* mag, float* ori, std::ptrdiff_t dst_stride);
void grad_mag_band_acos_index(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width,
                              int rows, bool row_above, bool row_below, float* mag, std::int32_t* acos_index,
                              std::ptrdiff_t dst_stride);
void resample(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride,
              const ResampleAxis& x, const ResampleAxis& y, float ratio, float* scratch);

// Portable arithmetic (simd/arithmetic.h): bit-exact with scalar::portable's kernels.
namespace portable {
void grad_mag(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height,
              float* mag, float* ori, std::ptrdiff_t dst_stride);
void grad_mag_band(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int rows,
                   bool row_above, bool row_below, float* mag, float* ori, std::ptrdiff_t dst_stride);
void grad_mag_band_acos_index(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width,
                              int rows, bool row_above, bool row_below, float* mag, std::int32_t* acos_index,
                              std::ptrdiff_t dst_stride);
}  // namespace portable

}  // namespace ubd::sse41
