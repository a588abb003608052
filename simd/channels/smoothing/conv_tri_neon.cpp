// NEON triangle filter: the schedule of simd/channels/smoothing/conv_tri_vector.h, 4 columns at a time,
// bit-exact with simd/channels/smoothing/conv_tri_scalar.cpp (see there for the operations).
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include <arm_neon.h>

#include "simd/channels/smoothing/conv_tri_vector.h"
#include "simd/channels/table/channel_kernels_named.h"
#include "simd/lanes/lanes_neon.h"

namespace ubd::neon {
namespace {

struct ConvTriLanes : Lanes {
  // vext: one instruction
  static constexpr bool kCheapShifts = true;
  // a + 2b. 2b is exact (a power-of-two scaling), so one rounding of a + 2b is what the
  // separate multiply and add give (unless 2b overflows, |b| >= 2^127): AArch64 fuses it.
#if defined(__aarch64__)
  static V add_twice(V a, V b) { return vfmaq_f32(a, b, vdupq_n_f32(2.0f)); }
#else
  static V add_twice(V a, V b) { return vaddq_f32(a, vaddq_f32(b, b)); }
#endif
  template <int K>
  static V shift(V a, V b) {  // lanes K .. K + 3 of a:b, 0 < K < 4
    return vextq_f32(a, b, K);
  }
};

}  // namespace

void conv_tri(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width, int height,
              int radius, float* scratch) {
  conv_tri_vector::conv_tri<ConvTriLanes>(src, src_stride, dst, dst_stride, width, height, radius, scratch);
}

}  // namespace ubd::neon
