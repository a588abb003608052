// NEON separable resampling (the pyramid's imResample step): the scalar two-pass scheme of
// simd/scalar/resample.cpp.
//
//  - Row pass: scalar. Each output has its own taps and NEON has no gather (ARMv7 not
//    even a 128-bit table lookup), so a lane-wise version would only add overhead.
//  - Column pass: 4 columns at a time, taps in order, the running sum kept in a register.
// Bit-exact with scalar: per output the first tap is a plain product and every further tap
// is added in index order, no fused multiply-add.
#include "simd/neon/fp_contract_off.h"  // first: see there

#include <arm_neon.h>

#include "simd/neon/channel_kernels_neon.h"
#include "simd/scalar/channel_scalar.h"

namespace ubd::neon {
namespace {

constexpr int kMaxTaps = 64;

void rows_pass(const float* src, std::ptrdiff_t src_stride, const ResampleAxis& x, int rows, float* scratch) {
  const int mid_w = x.dst_len;
  for (int r = 0; r < rows; ++r) {
    const float* in = src + r * src_stride;
    float* out = scratch + static_cast<std::ptrdiff_t>(r) * mid_w;
    for (int d = 0; d < mid_w; ++d) {
      int t = x.begin[d];
      const int end = x.begin[d + 1];
      float acc = in[x.index[t]] * x.weight[t];
      for (++t; t < end; ++t) acc += in[x.index[t]] * x.weight[t];
      out[d] = acc;
    }
  }
}

void columns_pass(const float* scratch, int mid_w, const ResampleAxis& y, float ratio, float* dst,
                  std::ptrdiff_t dst_stride) {
  const float* rows[kMaxTaps];
  float weights[kMaxTaps];
  for (int d = 0; d < y.dst_len; ++d) {
    float* out = dst + d * dst_stride;
    const int first = y.begin[d], taps = y.begin[d + 1] - first;
    if (taps > kMaxTaps) {  // the scalar loop, as is
      int t = first;
      const float* row = scratch + static_cast<std::ptrdiff_t>(y.index[t]) * mid_w;
      float w = y.weight[t] * ratio;
      for (int i = 0; i < mid_w; ++i) out[i] = row[i] * w;
      for (++t; t < first + taps; ++t) {
        row = scratch + static_cast<std::ptrdiff_t>(y.index[t]) * mid_w;
        w = y.weight[t] * ratio;
        for (int i = 0; i < mid_w; ++i) out[i] += row[i] * w;
      }
      continue;
    }
    for (int t = 0; t < taps; ++t) {
      rows[t] = scratch + static_cast<std::ptrdiff_t>(y.index[first + t]) * mid_w;
      weights[t] = y.weight[first + t] * ratio;
    }
    int i = 0;
    for (; i + 4 <= mid_w; i += 4) {
      float32x4_t acc = vmulq_f32(vld1q_f32(rows[0] + i), vdupq_n_f32(weights[0]));
      for (int t = 1; t < taps; ++t) acc = vaddq_f32(acc, vmulq_f32(vld1q_f32(rows[t] + i), vdupq_n_f32(weights[t])));
      vst1q_f32(out + i, acc);
    }
    for (; i < mid_w; ++i) {
      float acc = rows[0][i] * weights[0];
      for (int t = 1; t < taps; ++t) acc += rows[t][i] * weights[t];
      out[i] = acc;
    }
  }
}

}  // namespace

void resample(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride,
              const ResampleAxis& x, const ResampleAxis& y, float ratio, float* scratch) {
  rows_pass(src, src_stride, x, y.src_len, scratch);
  columns_pass(scratch, x.dst_len, y, ratio, dst, dst_stride);
}

}  // namespace ubd::neon
