// The AVX2 and AVX-512 fused level passes alone (simd/resample/resample_<isa>.cpp): what
// their tables' resample_smooth runs when it takes the call (resample_smooth_fused_or_composed,
// simd/resample/resample_smooth_composed.h), exposed so that tests can tell it took it from the
// composition it falls back to. Plain declarations: includable from any file.
//
// ChannelKernels::resample_smooth for the calls the fused pass takes, bit for bit the
// composition. Returns false, writing nothing, for any other: radius other than 1, no
// output, x an exact 2:1 shrink, x refused by the permute plan, rows wider than 1024
// outputs, an output row of more than 64 column taps, or a dst plane overlapping a src plane.
#pragma once

#include <cstddef>

#include "simd/channel_kernels.h"

namespace ubd {

using ResampleSmoothFused = bool(const float* const* src, std::ptrdiff_t src_stride, float* const* dst,
                                 std::ptrdiff_t dst_stride, int planes, const ResampleAxis& x, const ResampleAxis& y,
                                 const float* ratio, int radius, float* resample_scratch);

// The tables of ISAs without a fused pass bind this one, which never takes the call (a function
// rather than a null pointer: comparing a function's address with null is not a constant
// expression under GCC's sanitizers).
inline bool no_fused_pass(const float* const*, std::ptrdiff_t, float* const*, std::ptrdiff_t, int, const ResampleAxis&,
                          const ResampleAxis&, const float*, int, float*) {
  return false;
}

namespace avx2 {
ResampleSmoothFused resample_smooth_fused;
}
namespace avx512 {
ResampleSmoothFused resample_smooth_fused;
}

}  // namespace ubd
