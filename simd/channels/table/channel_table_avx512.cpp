// The AVX-512 channel kernel tables (both arithmetics): simd/channels/table/channel_table_vector.h
// bound to the AVX-512 lanes, approximations and named kernels.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/approx/approx_avx512.h"
#include "simd/channels/color/pixel_bytes_avx512.h"
#include "simd/channels/gradient/grad_mag_lanes_avx512.h"
#include "simd/channels/table/channel_kernel_tables.h"
#include "simd/channels/table/channel_kernels_avx512.h"
#include "simd/channels/table/channel_table_vector.h"
#include "simd/lanes/lanes_avx512.h"

namespace ubd {
namespace {

struct Avx512Kernels {
  using Lanes = avx512::Lanes;
  using Pixels = avx512::Pixels;
  using GradMagLanes = avx512::GradMagLanes;
  using Rcp = avx512::ReferenceRcp;
  using RcpPositiveNormal = avx512::ReferenceRcpPositiveNormal;
  using LbpTable = avx512::Table256InRegisters;
  static constexpr auto conv_tri = avx512::conv_tri;
  static constexpr auto resample = avx512::resample;
  // Fused resample + smooth (simd/resample/resample_smooth_avx512.cpp).
  static constexpr auto resample_smooth = avx512::resample_smooth;
};

}  // namespace

const ChannelKernels& avx512_channel_kernels(Arithmetic arithmetic) {
  using Kernels = Avx512Kernels;
  static constexpr ChannelKernels reference = channel_table_vector::table<Kernels, false>();
  static constexpr ChannelKernels portable = channel_table_vector::table<Kernels, true>();
  return arithmetic == Arithmetic::kPortable ? portable : reference;
}

}  // namespace ubd
