// The AVX2 channel kernel tables (both arithmetics): simd/channels/table/channel_table_vector.h
// bound to the AVX2 lanes, approximations and named kernels.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/color/pixel_bytes_avx2.h"
#include "simd/channels/gradient/grad_mag_lanes_avx2.h"
#include "simd/channels/table/channel_kernel_tables.h"
#include "simd/channels/table/channel_table_vector.h"
#include "simd/lanes/lanes_avx2.h"

namespace ubd {

const ChannelKernels& avx2_channel_kernels(Arithmetic arithmetic) {
  // Fused resample + smooth: simd/resample/resample_smooth_avx2.cpp.
  using L = avx2::Lanes;
  using Binding =
      channel_table_vector::Binding<L, avx2::Pixels, avx2::GradMagLanes, avx2::approx_state, lbp_vector::LookupTable<L>,
                                    avx2::conv_tri, avx2::resample, avx2::resample_smooth>;
  return channel_table_vector::tables<Binding>(arithmetic);
}

}  // namespace ubd
