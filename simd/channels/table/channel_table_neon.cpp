// The NEON channel kernel tables (both arithmetics): simd/channels/table/channel_table_vector.h
// bound to the NEON lanes, pixel reader, gradient operations, rcp/rsqrt state and named kernels.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/color/pixel_bytes_neon.h"
#include "simd/channels/gradient/grad_mag_lanes_neon.h"
#include "simd/channels/table/channel_kernel_tables.h"
#include "simd/channels/table/channel_table_vector.h"
#include "simd/lanes/lanes_neon.h"

namespace ubd {

const ChannelKernels& neon_channel_kernels(Arithmetic arithmetic) {
  return channel_table_vector::tables<channel_table_vector::Binding<
      neon::Lanes, neon::Pixels, neon::GradMagLanes, neon::approx_state, neon::conv_tri, neon::resample>>(arithmetic);
}

}  // namespace ubd
