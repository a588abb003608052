// The NEON channel kernel tables (both arithmetics): simd/channels/table/channel_table_vector.h
// bound to the NEON lanes, approximations and named kernels.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/approx/approx_neon.h"
#include "simd/channels/color/pixel_bytes_neon.h"
#include "simd/channels/gradient/grad_mag_lanes_neon.h"
#include "simd/channels/table/channel_kernel_tables.h"
#include "simd/channels/table/channel_kernels_neon.h"
#include "simd/channels/table/channel_table_vector.h"
#include "simd/lanes/lanes_neon.h"
#include "simd/resample/resample_smooth_composed.h"

namespace ubd {
namespace {

struct NeonKernels {
  using Lanes = neon::Lanes;
  using Pixels = neon::Pixels;
  using GradMagLanes = neon::GradMagLanes;
  using Rcp = neon::ReferenceRcp;
  using RcpPositiveNormal = neon::ReferenceRcpPositiveNormal;
  using LbpTable = lbp_vector::LookupTable<neon::Lanes>;
  static constexpr auto conv_tri = neon::conv_tri;
  static constexpr auto resample = neon::resample;
  // No fused form: the composition of this ISA's resample and conv_tri
  // (simd/resample/resample_smooth_composed.h).
  static constexpr auto resample_smooth = resample_smooth_composed<neon::resample, neon::conv_tri>;
};

}  // namespace

const ChannelKernels& neon_channel_kernels(Arithmetic arithmetic) {
  using Kernels = NeonKernels;
  static constexpr ChannelKernels reference = channel_table_vector::table<Kernels, false>();
  static constexpr ChannelKernels portable = channel_table_vector::table<Kernels, true>();
  return arithmetic == Arithmetic::kPortable ? portable : reference;
}

}  // namespace ubd
