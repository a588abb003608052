// The vector channel kernels that have schedules of their own (conv_tri:
// simd/channels/smoothing/conv_tri_<isa>.cpp; resample: simd/resample/; the fused resample +
// smooth: simd/resample/resample_smooth_fused.h), named entries of an ISA's tables
// (channel_table_<isa>.cpp); the other entries are family templates bound there. Same
// contracts as the entries of simd/channel_kernels.h, and bit-exact with the scalar reference
// (tests/unit/channel_kernels_isa_test.cpp).
//
// Declared through the table's own entry types, so that a definition whose signature drifts from
// its table entry is a link error, not a silent overload. Plain declarations: includable from a
// file built with any ISA's flags.
//
// AVX-512 has named kernels because they measured faster than AVX2's (on AMD Zen 5; cores that
// split 512-bit operations in halves, like Zen 4, gain only where 16 lanes save instructions);
// its resample hands x-only exact halving and the axes its permute plan refuses to
// avx2::resample.
#pragma once

#include <type_traits>

#include "simd/channel_kernels.h"

namespace ubd {

using ConvTriKernel = std::remove_pointer_t<decltype(ChannelKernels::conv_tri)>;
using ResampleKernel = std::remove_pointer_t<decltype(ChannelKernels::resample)>;

namespace sse41 {
ConvTriKernel conv_tri;
ResampleKernel resample;
}  // namespace sse41

namespace avx2 {
ConvTriKernel conv_tri;
ResampleKernel resample;
}  // namespace avx2

namespace avx512 {
ConvTriKernel conv_tri;
ResampleKernel resample;
}  // namespace avx512

namespace neon {
ConvTriKernel conv_tri;
ResampleKernel resample;
}  // namespace neon

}  // namespace ubd
