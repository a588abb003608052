// The AVX2 LBP: simd/channels/lbp/lbp_vector.h bound to the AVX2 lanes, 8 pixels at a
// time, the pattern values looked up by a gather.
#include "simd/lanes/fp_contract_off_avx2.h"  // first: see there

#include "simd/channels/lbp/lbp_vector.h"
#include "simd/channels/table/channel_kernels_avx2.h"
#include "simd/lanes/lanes_avx2.h"

namespace ubd::avx2 {

void lbp(const float* gray, std::ptrdiff_t src_stride, int width, int height, float* dst,
         std::ptrdiff_t dst_stride) {
  lbp_vector::lbp<Lanes, lbp_vector::LookupTable<Lanes>>(gray, src_stride, width, height, dst, dst_stride);
}

}  // namespace ubd::avx2
