// The SSE4.1 channel kernel tables (both arithmetics): simd/channels/table/channel_table_vector.h
// bound to the SSE4.1 lanes, pixel reader, gradient operations, rcp/rsqrt state and named kernels.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/color/pixel_bytes_sse41.h"
#include "simd/channels/gradient/grad_mag_lanes_sse41.h"
#include "simd/channels/table/channel_kernel_tables.h"
#include "simd/channels/table/channel_table_vector.h"
#include "simd/lanes/lanes_sse41.h"

namespace ubd {

const ChannelKernels& sse41_channel_kernels(Arithmetic arithmetic) {
  return channel_table_vector::tables<channel_table_vector::Binding<
      sse41::Lanes, sse41::Pixels, sse41::GradMagLanes, sse41::approx_state, sse41::conv_tri, sse41::resample>>(
      arithmetic);
}

}  // namespace ubd
