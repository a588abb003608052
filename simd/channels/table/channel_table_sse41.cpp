// The SSE4.1 channel kernel tables (both arithmetics): simd/channels/table/channel_table_vector.h
// bound to the SSE4.1 lanes, approximations and named kernels.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/approx/approx_sse41.h"
#include "simd/channels/color/pixel_bytes_sse41.h"
#include "simd/channels/gradient/grad_mag_lanes_sse41.h"
#include "simd/channels/table/channel_kernel_tables.h"
#include "simd/channels/table/channel_kernels_sse41.h"
#include "simd/channels/table/channel_table_vector.h"
#include "simd/lanes/lanes_sse41.h"
#include "simd/resample/resample_smooth_composed.h"

namespace ubd {
namespace {

struct Sse41Kernels {
  using Lanes = sse41::Lanes;
  using Pixels = sse41::Pixels;
  using GradMagLanes = sse41::GradMagLanes;
  using Rcp = sse41::ReferenceRcp;
  using RcpPositiveNormal = sse41::ReferenceRcpPositiveNormal;
  using LbpTable = lbp_vector::LookupTable<sse41::Lanes>;
  static constexpr auto conv_tri = sse41::conv_tri;
  static constexpr auto resample = sse41::resample;
  // No fused form: the composition of this ISA's resample and conv_tri
  // (simd/resample/resample_smooth_composed.h).
  static constexpr auto resample_smooth = resample_smooth_composed<sse41::resample, sse41::conv_tri>;
};

}  // namespace

const ChannelKernels& sse41_channel_kernels(Arithmetic arithmetic) {
  using Kernels = Sse41Kernels;
  static constexpr ChannelKernels reference = channel_table_vector::table<Kernels, false>();
  static constexpr ChannelKernels portable = channel_table_vector::table<Kernels, true>();
  return arithmetic == Arithmetic::kPortable ? portable : reference;
}

}  // namespace ubd
