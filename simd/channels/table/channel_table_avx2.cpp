// The AVX2 channel kernel tables (both arithmetics): simd/channels/table/channel_table_vector.h
// bound to the AVX2 lanes, approximations and named kernels.
#include "simd/lanes/fp_contract_off_avx2.h"  // first: see there

#include "simd/channels/approx/approx_avx2.h"
#include "simd/channels/color/pixel_bytes_avx2.h"
#include "simd/channels/table/channel_kernel_tables.h"
#include "simd/channels/table/channel_kernels_avx2.h"
#include "simd/channels/table/channel_table_vector.h"
#include "simd/lanes/lanes_avx2.h"

namespace ubd {
namespace {

struct Avx2Kernels {
  using Lanes = avx2::Lanes;
  using Pixels = avx2::Pixels;
  using Rcp = avx2::ReferenceRcp;
  using RcpPositiveNormal = avx2::ReferenceRcpPositiveNormal;
  using LbpTable = lbp_vector::LookupTable<avx2::Lanes>;
  static constexpr auto conv_tri = avx2::conv_tri;
  static constexpr auto grad_mag = avx2::grad_mag;
  static constexpr auto grad_mag_band = avx2::grad_mag_band;
  static constexpr auto grad_mag_band_acos_index = avx2::grad_mag_band_acos_index;
  static constexpr auto portable_grad_mag = avx2::portable::grad_mag;
  static constexpr auto portable_grad_mag_band = avx2::portable::grad_mag_band;
  static constexpr auto portable_grad_mag_band_acos_index = avx2::portable::grad_mag_band_acos_index;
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
