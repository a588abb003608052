// Separable resampling of channel planes (the toolbox's imResampleMex, used by the pyramid
// to resample the colour image to each octave and to approximate the in-between scales).
//
// Coefficients per axis, computed in float as the reference does, with s = dst/src:
//  - shrinking: output d covers input [d/s, (d+1)/s); every input sample inside gets weight
//    s, the partially covered first and last ones the covered fraction times s; weights of
//    at most 1e-3 * s are dropped, and a set summing to more than 1 is renormalised;
//  - enlarging (or equal size): linear interpolation at (d + .5)/s - .5 between the two
//    neighbouring samples, clamped to the first/last sample outside the interior.
// The plane is resampled along rows first (into scratch), then along columns, and the
// column weights carry the caller's ratio.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include <cmath>

#include "simd/channels/table/channel_scalar.h"

namespace ubd {

void build_resample_axis(int src_len, int dst_len, int* begin, int* index, float* weight, ResampleAxis* out) {
  const float s = static_cast<float>(dst_len) / static_cast<float>(src_len);
  const float s_inv = 1 / s;
  int n = 0;
  if (src_len > dst_len) {
    const float min_weight = 1e-3f * s;
    for (int d = 0; d < dst_len; ++d) {
      begin[d] = n;
      const float a0f = static_cast<float>(d) * s_inv;
      const float a1f = a0f + s_inv;
      const int a0 = static_cast<int>(std::ceil(a0f));
      const int a1 = static_cast<int>(a1f);
      float total = 0;
      for (int a = a0 - 1; a < a1 + 1; ++a) {
        float w = s;
        if (a == a0 - 1) w = (static_cast<float>(a0) - a0f) * s;
        else if (a == a1) w = (a1f - static_cast<float>(a1)) * s;
        if (w > min_weight && a >= 0 && a < src_len) {
          index[n] = a;
          weight[n] = w;
          ++n;
          total += w;
        }
      }
      if (total > 1)
        for (int t = begin[d]; t < n; ++t) weight[t] /= total;
    }
  } else {
    for (int d = 0; d < dst_len; ++d) {
      begin[d] = n;
      const float af = (0.5f + static_cast<float>(d)) * s_inv - 0.5f;
      const int a = static_cast<int>(std::floor(af));
      if (a >= 0 && a < src_len - 1) {
        const float w = 1 - (af - static_cast<float>(a));
        index[n] = a;
        weight[n] = w;
        ++n;
        if (w < 1) {
          index[n] = a + 1;
          weight[n] = 1 - w;
          ++n;
        }
      } else {
        index[n] = a < 0 ? 0 : src_len - 1;
        weight[n] = 1;
        ++n;
      }
    }
  }
  begin[dst_len] = n;
  out->src_len = src_len;
  out->dst_len = dst_len;
  out->begin = begin;
  out->index = index;
  out->weight = weight;
}

namespace scalar {

void resample(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, const ResampleAxis& x,
              const ResampleAxis& y, float ratio, float* scratch) {
  const int mid_w = x.dst_len;
  // Along rows: every input row -> scratch row of x.dst_len samples.
  for (int r = 0; r < y.src_len; ++r) {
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
  // Along columns: weighted sums of scratch rows, scaled by ratio.
  for (int d = 0; d < y.dst_len; ++d) {
    float* out = dst + d * dst_stride;
    int t = y.begin[d];
    const int end = y.begin[d + 1];
    const float* row = scratch + static_cast<std::ptrdiff_t>(y.index[t]) * mid_w;
    float w = y.weight[t] * ratio;
    for (int i = 0; i < mid_w; ++i) out[i] = row[i] * w;
    for (++t; t < end; ++t) {
      row = scratch + static_cast<std::ptrdiff_t>(y.index[t]) * mid_w;
      w = y.weight[t] * ratio;
      for (int i = 0; i < mid_w; ++i) out[i] += row[i] * w;
    }
  }
}

}  // namespace scalar
}  // namespace ubd
