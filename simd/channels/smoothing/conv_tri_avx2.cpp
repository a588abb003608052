// AVX2 triangle filter: the schedule of simd/channels/smoothing/conv_tri_vector.h, 8 columns at a time,
// bit-exact with simd/channels/smoothing/conv_tri_scalar.cpp (see there for the operations).
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include <immintrin.h>

#include "simd/channels/table/channel_kernels_named.h"
#include "simd/channels/smoothing/conv_tri_vector.h"
#include "simd/lanes/lanes_avx2.h"

namespace ubd::avx2 {

void conv_tri(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width, int height,
              int radius, float* scratch) {
  conv_tri_vector::conv_tri<Lanes>(src, src_stride, dst, dst_stride, width, height, radius, scratch);
}

}  // namespace ubd::avx2
