// AVX-512 exact 2:1 resampling (both axes halved), the fast path of avx512::resample for the
// pyramid's scale-1/2 image and octaves: see resample_half_avx512.cpp.
#pragma once

#include <cstddef>

#include "simd/channel_kernels.h"

namespace ubd::avx512 {

// dst = ratio * resample(src), as ChannelKernels::resample, when both axes are exact 2:1
// shrinks (resample_vector::is_exact_halving) and dst does not overlap src; needs no scratch.
// Returns false, writing nothing, for any other call.
bool resample_half(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride,
                   const ResampleAxis& x, const ResampleAxis& y, float ratio);

}  // namespace ubd::avx512
