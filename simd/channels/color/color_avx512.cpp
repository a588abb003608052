// The AVX-512 colour conversions (grey, LUV in both arithmetics): simd/channels/color/color_vector.h
// bound to the AVX-512 lanes and pixel reader, 16 (the row tail as one masked vector) pixels per step.
#include "simd/lanes/fp_contract_off_avx2.h"  // first: the same rule as the AVX2 files (see there)

#include "simd/channels/approx/approx_avx512.h"
#include "simd/channels/color/color_vector.h"
#include "simd/channels/color/pixel_bytes_avx512.h"
#include "simd/channels/table/channel_kernels_avx512.h"
#include "simd/lanes/lanes_avx512.h"

namespace ubd::avx512 {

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

}  // namespace ubd::avx512
