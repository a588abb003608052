// SSE4.1 separable resampling (the pyramid's imResample step): the scalar two-pass scheme of
// simd/scalar/resample.cpp.
//
//  - Row pass: scalar. Each output has its own taps and SSE4.1 has neither a gather nor
//    a variable float permute (the AVX2 version uses both), so a lane-wise version would
//    only add overhead.
//  - Column pass: 4 columns at a time, taps in order, the running sum kept in a register.
// Bit-exact with scalar: per output the first tap is a plain product and every further tap
// is added in index order, no FMA.
#include "simd/sse41/fp_contract_off.h"  // first: see there

#include <smmintrin.h>

#include "simd/sse41/channel_kernels_sse41.h"
#include "simd/scalar/channel_scalar.h"

namespace ubd::sse41 {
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
      __m128 acc = _mm_mul_ps(_mm_loadu_ps(rows[0] + i), _mm_set1_ps(weights[0]));
      for (int t = 1; t < taps; ++t) acc = _mm_add_ps(acc, _mm_mul_ps(_mm_loadu_ps(rows[t] + i), _mm_set1_ps(weights[t])));
      _mm_storeu_ps(out + i, acc);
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

}  // namespace ubd::sse41
