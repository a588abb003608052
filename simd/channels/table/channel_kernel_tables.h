// Per-ISA channel kernel tables, one accessor per instruction-set directory
// (simd/channels/table/channel_table_<isa>.cpp), for the dispatcher
// (simd/channels/table/channel_kernels.cpp).
#pragma once

#include "simd/channel_kernels.h"

namespace ubd {

// Each ISA's table for an arithmetic. Declared for every ISA; defined, and referenced
// (UBD_IF_<ISA>), only where compiled in.
const ChannelKernels& scalar_channel_kernels(Arithmetic arithmetic);
decltype(scalar_channel_kernels) sse41_channel_kernels;
decltype(scalar_channel_kernels) avx2_channel_kernels;
decltype(scalar_channel_kernels) avx512_channel_kernels;
decltype(scalar_channel_kernels) neon_channel_kernels;

}  // namespace ubd
