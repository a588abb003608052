// ChannelKernels::resample_smooth as the composition of an ISA's resample and conv_tri
// kernels: the specification (the scalar table's entry, simd/resample/resample_smooth_scalar.cpp),
// the entry of the tables without a fused form, and the fallback of the fused ones for what
// they do not take (radii other than 1, axes their row pass refuses); and the vector tables'
// entry, fused where it can be.
#pragma once

#include <cstddef>

#include "simd/channel_kernels.h"
#include "simd/channels/table/channel_kernels_named.h"
#include "simd/resample/resample_smooth_fused.h"

namespace ubd {
namespace {  // internal linkage: each ISA's file instantiates it with its own kernels

// Per plane: resample into dst, then smooth dst in place.
template <ResampleKernel* kResample, ConvTriKernel* kConvTri>
void resample_smooth_composed(const float* const* src, std::ptrdiff_t src_stride, float* const* dst,
                              std::ptrdiff_t dst_stride, int planes, const ResampleAxis& x, const ResampleAxis& y,
                              const float* ratio, int radius, float* resample_scratch, float* smooth_scratch) {
  for (int p = 0; p < planes; ++p) {
    kResample(src[p], src_stride, dst[p], dst_stride, x, y, ratio[p], resample_scratch);
    kConvTri(dst[p], dst_stride, dst[p], dst_stride, x.dst_len, y.dst_len, radius, smooth_scratch);
  }
}

// The entry of a table: kFused (simd/resample/resample_smooth_fused.h) where it takes the call,
// else (and without a fused pass, kFused = no_fused_pass) the composition.
template <ResampleSmoothFused* kFused, ResampleKernel* kResample, ConvTriKernel* kConvTri>
void resample_smooth_fused_or_composed(const float* const* src, std::ptrdiff_t src_stride, float* const* dst,
                                       std::ptrdiff_t dst_stride, int planes, const ResampleAxis& x,
                                       const ResampleAxis& y, const float* ratio, int radius, float* resample_scratch,
                                       float* smooth_scratch) {
  if (kFused(src, src_stride, dst, dst_stride, planes, x, y, ratio, radius, resample_scratch)) return;
  resample_smooth_composed<kResample, kConvTri>(src, src_stride, dst, dst_stride, planes, x, y, ratio, radius,
                                                resample_scratch, smooth_scratch);
}

}  // namespace
}  // namespace ubd
