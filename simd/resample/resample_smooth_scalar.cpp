// The scalar level pass, the specification of ChannelKernels::resample_smooth: the scalar
// resample, then the scalar triangle filter in place (simd/resample/resample_smooth_composed.h).
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/resample/resample_smooth_composed.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::scalar {

void resample_smooth(const float* const* src, std::ptrdiff_t src_stride, float* const* dst, std::ptrdiff_t dst_stride,
                     int planes, const ResampleAxis& x, const ResampleAxis& y, const float* ratio, int radius,
                     float* resample_scratch, float* smooth_scratch) {
  resample_smooth_composed<resample, conv_tri>(src, src_stride, dst, dst_stride, planes, x, y, ratio, radius,
                                               resample_scratch, smooth_scratch);
}

}  // namespace ubd::scalar
