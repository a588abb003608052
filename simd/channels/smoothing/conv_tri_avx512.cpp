// AVX-512 triangle filter: the schedule of simd/channels/smoothing/conv_tri_vector.h, 16 columns at a time,
// bit-exact with simd/channels/smoothing/conv_tri_scalar.cpp (see there for the operations). Against AVX2 the
// gain is the lane shift: one valignd, so the radius >= 2 row pass runs in registers.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/table/channel_kernels_named.h"
#include "simd/lanes/intrinsics_avx512.h"
#include "simd/channels/smoothing/conv_tri_vector.h"
#include "simd/lanes/lanes_avx512.h"

namespace ubd::avx512 {

void conv_tri(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width, int height,
              int radius, float* scratch) {
  conv_tri_vector::conv_tri<Lanes>(src, src_stride, dst, dst_stride, width, height, radius, scratch);
}

}  // namespace ubd::avx512
