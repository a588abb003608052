// The AVX2 colour conversions (grey, LUV in both arithmetics): simd/channels/color/color_vector.h
// bound to the AVX2 lanes and pixel reader, 8 pixels per step.
#include "simd/lanes/fp_contract_off_avx2.h"  // first: see there

#include "simd/channels/approx/approx_avx2.h"
#include "simd/channels/color/color_vector.h"
#include "simd/channels/color/pixel_bytes_avx2.h"
#include "simd/channels/table/channel_kernels_avx2.h"
#include "simd/lanes/lanes_avx2.h"

namespace ubd::avx2 {

void gray(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height,
          float* dst, std::ptrdiff_t dst_stride) {
  color_vector::gray<Lanes, Pixels>(src, src_stride, layout, width, height, dst, dst_stride);
}

void luv(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height, float* l,
         float* u, float* v, std::ptrdiff_t dst_stride) {
  color_vector::luv<Lanes, Pixels, ReferenceRcpPositiveNormal, false>(src, src_stride, layout, width, height, l, u,
                                                                       v, dst_stride);
}

namespace portable {

void luv(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height, float* l,
         float* u, float* v, std::ptrdiff_t dst_stride) {
  color_vector::luv<Lanes, Pixels, ReferenceRcpPositiveNormal, true>(src, src_stride, layout, width, height, l, u,
                                                                      v, dst_stride);
}

}  // namespace portable

}  // namespace ubd::avx2
