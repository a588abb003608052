// The AVX2 channel kernel tables (both arithmetics): simd/channels/table/channel_table_vector.h
// bound to the AVX2 lanes, pixel reader, gradient operations, rcp/rsqrt state and named kernels.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/color/pixel_bytes_avx2.h"
#include "simd/channels/gradient/grad_mag_lanes_avx2.h"
#include "simd/channels/table/channel_kernel_tables.h"
#include "simd/channels/table/channel_table_vector.h"
#include "simd/lanes/lanes_avx2.h"

namespace ubd {

const ChannelKernels& avx2_channel_kernels(Arithmetic arithmetic) {
  // The fused resample + smooth of simd/resample/resample_avx2.cpp.
  return channel_table_vector::tables<
      channel_table_vector::Binding<avx2::Lanes, avx2::Pixels, avx2::GradMagLanes, avx2::approx_state, avx2::conv_tri,
                                    avx2::resample, lbp_vector::LookupTable<avx2::Lanes>, avx2::resample_smooth_fused>>(
      arithmetic);
}

}  // namespace ubd
