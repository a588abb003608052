// The NEON channel kernel tables (both arithmetics): simd/channels/table/channel_table_vector.h
// bound to the NEON lanes, approximations and named kernels.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/color/pixel_bytes_neon.h"
#include "simd/channels/gradient/grad_mag_lanes_neon.h"
#include "simd/channels/table/channel_kernel_tables.h"
#include "simd/channels/table/channel_table_vector.h"
#include "simd/lanes/lanes_neon.h"
#include "simd/resample/resample_smooth_composed.h"

namespace ubd {

const ChannelKernels& neon_channel_kernels(Arithmetic arithmetic) {
  // No fused resample + smooth: the composition of its resample and conv_tri
  // (simd/resample/resample_smooth_composed.h).
  using L = neon::Lanes;
  using Binding = channel_table_vector::Binding<L, neon::Pixels, neon::GradMagLanes, neon::approx_state,
                                                lbp_vector::LookupTable<L>, neon::conv_tri, neon::resample,
                                                resample_smooth_composed<neon::resample, neon::conv_tri>>;
  return channel_table_vector::tables<Binding>(arithmetic);
}

}  // namespace ubd
