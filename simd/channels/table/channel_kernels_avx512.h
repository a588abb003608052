// The AVX-512 channel kernels that have schedules of their own, named entries of the AVX-512
// tables (channel_table_avx512.cpp); the other entries are family templates bound there to
// the AVX-512 lanes. These named ones exist because they measured faster than their AVX2
// versions (on AMD Zen 5; cores that split 512-bit operations in halves, like Zen 4, gain
// only where 16 lanes save instructions); some hand calls to their AVX2 twins: resample
// gives x-only exact halving and axes its permute plan refuses to avx2::resample. Same
// contracts as the entries of simd/channel_kernels.h, bit-exact with the scalar reference.
#pragma once

#include "simd/channel_kernels.h"

namespace ubd::avx512 {

void conv_tri(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width, int height,
              int radius, float* scratch);
void resample(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, const ResampleAxis& x,
              const ResampleAxis& y, float ratio, float* scratch);
void resample_smooth(const float* const* src, std::ptrdiff_t src_stride, float* const* dst, std::ptrdiff_t dst_stride,
                     int planes, const ResampleAxis& x, const ResampleAxis& y, const float* ratio, int radius,
                     float* resample_scratch, float* smooth_scratch);

}  // namespace ubd::avx512
