// AVX2 triangle filter: the schedule of simd/channels/smoothing/conv_tri_vector.h, 8 columns at a time,
// bit-exact with simd/channels/smoothing/conv_tri_scalar.cpp (see there for the operations).
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include <immintrin.h>

#include "simd/channels/table/channel_kernels_named.h"
#include "simd/channels/smoothing/filter_lanes_avx2.h"
#include "simd/channels/smoothing/conv_tri_vector.h"

namespace ubd::avx2 {
namespace {

struct ConvTriLanes : FilterLanes {
  // Lane shifts take two instructions (vperm2f128 + vpalignr): the row pass of radius >= 2 measured 8%
  // slower with them than with unaligned loads
  static constexpr bool kCheapShifts = false;
};

}  // namespace

void conv_tri(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width, int height,
              int radius, float* scratch) {
  conv_tri_vector::conv_tri<ConvTriLanes>(src, src_stride, dst, dst_stride, width, height, radius, scratch);
}

}  // namespace ubd::avx2
