// The AVX-512 channel kernel tables (both arithmetics): simd/channels/table/channel_table_vector.h
// bound to the AVX-512 lanes, pixel reader, gradient operations, rcp/rsqrt state and named kernels.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/color/pixel_bytes_avx512.h"
#include "simd/channels/gradient/grad_mag_lanes_avx512.h"
#include "simd/channels/table/channel_kernel_tables.h"
#include "simd/channels/table/channel_table_vector.h"
#include "simd/lanes/lanes_avx512.h"

namespace ubd {

const ChannelKernels& avx512_channel_kernels(Arithmetic arithmetic) {
  // The LBP table in registers (simd/lanes/lanes_avx512.h); the fused resample + smooth of
  // simd/resample/resample_avx512.cpp.
  return channel_table_vector::tables<channel_table_vector::Binding<
      avx512::Lanes, avx512::Pixels, avx512::GradMagLanes, avx2::approx_state, avx512::conv_tri, avx512::resample,
      avx512::Table256InRegisters, avx512::resample_smooth_fused>>(arithmetic);
}

}  // namespace ubd
