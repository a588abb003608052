// The AVX2 fused level pass alone (simd/resample/resample_smooth_avx2.cpp): what
// avx2::resample_smooth runs when it takes the call, exposed so that tests can tell it took
// it from the composition it falls back to.
#pragma once

#include <cstddef>

#include "simd/channel_kernels.h"

namespace ubd::avx2 {

// ChannelKernels::resample_smooth for the calls the fused pass takes, bit for bit the
// composition. Returns false, writing nothing, for any other: radius other than 1, no
// output, x an exact 2:1 shrink, x refused by the permute plan, rows wider than 1024
// outputs, an output row of more than 64 column taps, or a dst plane overlapping a src plane.
bool resample_smooth_fused(const float* const* src, std::ptrdiff_t src_stride, float* const* dst,
                           std::ptrdiff_t dst_stride, int planes, const ResampleAxis& x, const ResampleAxis& y,
                           const float* ratio, int radius, float* resample_scratch);

}  // namespace ubd::avx2
