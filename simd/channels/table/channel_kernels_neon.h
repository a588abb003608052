// The NEON channel kernels that have schedules of their own (conv_tri, resample:
// simd/channels/smoothing/conv_tri_neon.cpp, simd/resample/), named entries of the NEON tables
// (channel_table_neon.cpp); the other entries are family templates bound there. Same contracts
// as simd/channel_kernels.h and bit-exact with the scalar reference
// (tests/unit/channel_kernels_isa_test.cpp).
#pragma once

#include "simd/channel_kernels.h"

namespace ubd::neon {

void conv_tri(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width, int height,
              int radius, float* scratch);
void resample(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, const ResampleAxis& x,
              const ResampleAxis& y, float ratio, float* scratch);

}  // namespace ubd::neon
