// The SSE4.1 block sums and in-place scaling: simd/channels/aggregate/aggregate_vector.h bound
// to the SSE4.1 lanes, cells in their natural lane order.
#include "simd/lanes/fp_contract_off_sse41.h"  // first: see there

#include "simd/channels/aggregate/aggregate_vector.h"
#include "simd/channels/table/channel_kernels_sse41.h"
#include "simd/lanes/lanes_sse41.h"

namespace ubd::sse41 {

void aggregate(const float* src, std::ptrdiff_t src_stride, int cells_w, int cells_h, int shrink,
               float multiplier, float* dst, std::ptrdiff_t dst_stride) {
  aggregate_vector::aggregate<aggregate_vector::NaturalCellOrder<Lanes>>(src, src_stride, cells_w, cells_h, shrink,
                                                                         multiplier, dst, dst_stride);
}

void multiply(float* data, std::ptrdiff_t stride, int width, int height, float factor) {
  aggregate_vector::multiply<Lanes>(data, stride, width, height, factor);
}

}  // namespace ubd::sse41
