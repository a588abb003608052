// The SSE4.1 channel kernel tables (both arithmetics): simd/channels/table/channel_table_vector.h
// bound to the SSE4.1 lanes, approximations and named kernels.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/color/pixel_bytes_sse41.h"
#include "simd/channels/gradient/grad_mag_lanes_sse41.h"
#include "simd/channels/table/channel_kernel_tables.h"
#include "simd/channels/table/channel_table_vector.h"
#include "simd/lanes/lanes_sse41.h"
#include "simd/resample/resample_smooth_composed.h"

namespace ubd {

const ChannelKernels& sse41_channel_kernels(Arithmetic arithmetic) {
  // No fused resample + smooth: the composition of its resample and conv_tri
  // (simd/resample/resample_smooth_composed.h).
  using L = sse41::Lanes;
  using Binding = channel_table_vector::Binding<L, sse41::Pixels, sse41::GradMagLanes, sse41::approx_state,
                                                lbp_vector::LookupTable<L>, sse41::conv_tri, sse41::resample,
                                                resample_smooth_composed<sse41::resample, sse41::conv_tri>>;
  return channel_table_vector::tables<Binding>(arithmetic);
}

}  // namespace ubd
