// The SSE4.1 LBP: simd/channels/lbp/lbp_vector.h bound to the SSE4.1 lanes, 4 pixels at a
// time, the pattern values looked up by four scalar loads.
#include "simd/lanes/fp_contract_off_sse41.h"  // first: see there

#include "simd/channels/lbp/lbp_vector.h"
#include "simd/channels/table/channel_kernels_sse41.h"
#include "simd/lanes/lanes_sse41.h"

namespace ubd::sse41 {

void lbp(const float* gray, std::ptrdiff_t src_stride, int width, int height, float* dst,
         std::ptrdiff_t dst_stride) {
  lbp_vector::lbp<Lanes, lbp_vector::LookupTable<Lanes>>(gray, src_stride, width, height, dst, dst_stride);
}

}  // namespace ubd::sse41
