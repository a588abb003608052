// One vector ISA's ChannelKernels table, written once: the family templates bound to the
// ISA's lanes, plus the kernels an ISA provides as named functions (schedules of its own:
// triangle filter, resampling). Instantiated by channel_table_<isa>.cpp, compiled with that
// ISA's flags, which only names its Binding; parameters outside a kernel's vector path (e.g.
// shrink != 4, > 4 bytes per pixel) fall back to scalar inside it.
//
// The tables are constexpr, hence constant-initialised: no code of an ISA runs before its CPU
// check (simd/isa.h).
#pragma once

#include <type_traits>

#include "simd/channel_kernels.h"
#include "simd/channels/aggregate/aggregate_vector.h"
#include "simd/channels/approx/approx_vector.h"
#include "simd/channels/color/color_vector.h"
#include "simd/channels/gradient/grad_mag_norm_vector.h"
#include "simd/channels/gradient/grad_mag_vector.h"
#include "simd/channels/histogram/grad_hist_vector.h"
#include "simd/channels/lbp/lbp_vector.h"
#include "simd/channels/table/channel_kernels_named.h"
#include "simd/resample/resample_smooth_composed.h"

namespace ubd::channel_table_vector {
// Internal linkage: each ISA's file compiles its own copy with its own instruction set flags.
namespace {

// What an ISA binds into its tables: Lanes (simd/lanes/lanes_<isa>.h), Pixels
// (simd/channels/color/pixel_bytes_<isa>.h), GradMagLanes (simd/channels/gradient/grad_mag_lanes_<isa>.h),
// the rcp/rsqrt state (simd/channels/approx/approx_state.h), the named kernels
// (simd/channels/table/channel_kernels_named.h), the lookup of the 256 LBP pattern values (by
// default the lanes' own) and the fused resample + smooth pass (simd/resample/resample_smooth_fused.h;
// by default none: the composition of the ISA's resample and conv_tri).
template <class LanesT, class PixelsT, class GradMagLanesT, ApproxState (*kApproxState)(), ConvTriKernel* kConvTri,
          ResampleKernel* kResample, class LbpTableT = lbp_vector::LookupTable<LanesT>,
          ResampleSmoothFused* kResampleSmoothFused = no_fused_pass>
struct Binding {
  using Lanes = LanesT;
  using Pixels = PixelsT;
  using GradMagLanes = GradMagLanesT;
  using Rcp = approx_vector::ReferenceRcp<LanesT, kApproxState>;
  using RcpPositiveNormal = approx_vector::ReferenceRcpPositiveNormal<LanesT, kApproxState>;
  using LbpTable = LbpTableT;
  static constexpr ConvTriKernel* conv_tri = kConvTri;
  static constexpr ResampleKernel* resample = kResample;
  static constexpr auto resample_smooth = resample_smooth_fused_or_composed<kResampleSmoothFused, kResample, kConvTri>;
};

template <class Isa, bool kPortable>
constexpr ChannelKernels table() {
  using L = typename Isa::Lanes;
  using Divide = std::conditional_t<kPortable, grad_mag_norm_vector::CorrectlyRoundedDivide<L>,
                                    grad_mag_norm_vector::ReferenceDivide<L, typename Isa::Rcp>>;
  ChannelKernels k{};
  k.luv = color_vector::luv<L, typename Isa::Pixels, typename Isa::RcpPositiveNormal, kPortable>;
  k.gray = color_vector::gray<L, typename Isa::Pixels>;
  k.conv_tri = Isa::conv_tri;
  k.grad_mag = grad_mag_vector::grad_mag<typename Isa::GradMagLanes, kPortable>;
  k.grad_mag_band = grad_mag_vector::grad_mag_band<typename Isa::GradMagLanes, kPortable>;
  k.grad_mag_band_acos_index = grad_mag_vector::grad_mag_band_acos_index<typename Isa::GradMagLanes, kPortable>;
  k.grad_mag_norm = grad_mag_norm_vector::grad_mag_norm<L, Divide>;
  k.grad_hist = grad_hist_vector::grad_hist<L>;
  k.grad_hist_acos_index = grad_hist_vector::grad_hist_acos_index<L>;
  k.lbp = lbp_vector::lbp<L, typename Isa::LbpTable>;
  k.aggregate = aggregate_vector::aggregate<L>;
  k.resample = Isa::resample;
  k.multiply = aggregate_vector::multiply<L>;
  k.resample_smooth = Isa::resample_smooth;
  return k;
}

// The ISA's table for an arithmetic (what <isa>_channel_kernels returns).
template <class Isa>
const ChannelKernels& tables(Arithmetic arithmetic) {
  static constexpr ChannelKernels reference = table<Isa, false>();
  static constexpr ChannelKernels portable = table<Isa, true>();
  return arithmetic == Arithmetic::kPortable ? portable : reference;
}

}  // namespace
}  // namespace ubd::channel_table_vector
