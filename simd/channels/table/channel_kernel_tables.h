// Per-ISA channel kernel tables, one accessor per instruction-set directory
// (simd/channels/table/channel_table_<isa>.cpp). Only the ones compiled into this binary exist; the
// dispatcher (simd/channels/table/channel_kernels.cpp) refers to them under UBD_HAVE_<ISA>.
#pragma once

#include "simd/channel_kernels.h"

namespace ubd {

// Each ISA's table for an arithmetic.
const ChannelKernels& scalar_channel_kernels(Arithmetic arithmetic);
#ifdef UBD_HAVE_SSE41
const ChannelKernels& sse41_channel_kernels(Arithmetic arithmetic);
#endif
#ifdef UBD_HAVE_AVX2
const ChannelKernels& avx2_channel_kernels(Arithmetic arithmetic);
#endif
#ifdef UBD_HAVE_AVX512
const ChannelKernels& avx512_channel_kernels(Arithmetic arithmetic);
#endif
#ifdef UBD_HAVE_NEON
const ChannelKernels& neon_channel_kernels(Arithmetic arithmetic);
#endif

}  // namespace ubd
