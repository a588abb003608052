// The AVX2 channel kernel tables (both arithmetics): simd/channels/table/channel_table_vector.h
// bound to the AVX2 lanes, approximations and named kernels.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/approx/approx_avx2.h"
#include "simd/channels/color/pixel_bytes_avx2.h"
#include "simd/channels/gradient/grad_mag_lanes_avx2.h"
#include "simd/channels/table/channel_kernel_tables.h"
#include "simd/channels/table/channel_kernels_avx2.h"
#include "simd/channels/table/channel_table_vector.h"
#include "simd/lanes/lanes_avx2.h"

namespace ubd {
namespace {

struct Avx2Kernels {
  using Lanes = avx2::Lanes;
  using Pixels = avx2::Pixels;
  using GradMagLanes = avx2::GradMagLanes;
  using Rcp = avx2::ReferenceRcp;
  using RcpPositiveNormal = avx2::ReferenceRcpPositiveNormal;
  using LbpTable = lbp_vector::LookupTable<avx2::Lanes>;
  static constexpr auto conv_tri = avx2::conv_tri;
  static constexpr auto resample = avx2::resample;
  // Fused resample + smooth (simd/resample/resample_smooth_avx2.cpp).
  static constexpr auto resample_smooth = avx2::resample_smooth;
};

}  // namespace

const ChannelKernels& avx2_channel_kernels(Arithmetic arithmetic) {
  using Kernels = Avx2Kernels;
  static constexpr ChannelKernels reference = channel_table_vector::table<Kernels, false>();
  static constexpr ChannelKernels portable = channel_table_vector::table<Kernels, true>();
  return arithmetic == Arithmetic::kPortable ? portable : reference;
}

}  // namespace ubd
