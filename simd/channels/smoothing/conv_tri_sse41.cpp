// SSE4.1 triangle filter: the schedule of simd/channels/smoothing/conv_tri_vector.h, 4 columns at a time,
// bit-exact with simd/channels/smoothing/conv_tri_scalar.cpp (see there for the operations).
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include <smmintrin.h>

#include "simd/channels/smoothing/conv_tri_vector.h"
#include "simd/channels/table/channel_kernels_named.h"
#include "simd/lanes/lanes_sse41.h"

namespace ubd::sse41 {
namespace {

struct ConvTriLanes : Lanes {
  // palignr: the row pass of radius >= 2 is 16% faster with shifts than with unaligned loads
  static constexpr bool kCheapShifts = true;
  static V add_twice(V a, V b) { return _mm_add_ps(a, _mm_add_ps(b, b)); }  // b + b = 2b exactly
  template <int K>
  static V shift(V a, V b) {  // lanes K .. K + 3 of a:b, 0 < K < 4
    return _mm_castsi128_ps(_mm_alignr_epi8(_mm_castps_si128(b), _mm_castps_si128(a), 4 * K));
  }
};

}  // namespace

void conv_tri(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width, int height,
              int radius, float* scratch) {
  conv_tri_vector::conv_tri<ConvTriLanes>(src, src_stride, dst, dst_stride, width, height, radius, scratch);
}

}  // namespace ubd::sse41
