// Column pass of the vector resampling schedule (simd/resample/resample_vector.h): one output row is
// the weighted sum of its taps' scratch rows (weights times the caller's ratio), in tap
// order, N columns per vector with the running sum in a register; 1-4 taps unrolled. The
// row's last vector is moved back to end at the last column (it recomputes a few columns
// with the same values); rows narrower than a vector take the scalar loop.
#pragma once

#include <cstddef>

#include "simd/channel_kernels.h"
#include "simd/resample/resample_lanes.h"

namespace ubd::resample_vector {
namespace {  // internal linkage, see resample_lanes.h

constexpr int kMaxColumnTaps = 64;  // taps of one output row held on the stack (beyond: scalar)

template <class L>
struct ColumnPass {
  using V = typename L::V;
  static constexpr int N = L::kLanes;

  template <int kTaps>
  static void vectors(const float* const* rows, const float* weights, int taps, int mid_w, float* out) {
    const int n = kTaps > 0 ? kTaps : taps;
    V w[kTaps > 0 ? kTaps : 1];
    for (int t = 0; t < kTaps; ++t) w[t] = L::splat(weights[t]);
    auto weight = [&](int t) { return kTaps > 0 ? w[t] : L::splat(weights[t]); };
    auto at = [&](int i) {
      V acc = L::mul(L::load(rows[0] + i), weight(0));
      for (int t = 1; t < n; ++t) acc = L::add(acc, L::mul(L::load(rows[t] + i), weight(t)));
      L::store(out + i, acc);
    };
    int i = 0;
    for (; i + N <= mid_w; i += N) at(i);
    if (i < mid_w) at(mid_w - N);
  }

  // Output row d of y from the scratch rows (x.dst_len = mid_w samples each).
  static void row(const float* scratch, int mid_w, const ResampleAxis& y, int d, float ratio, float* out) {
    const int first = y.begin[d], taps = y.begin[d + 1] - first;
    if (taps > kMaxColumnTaps) {  // the scalar loop, as is
      int t = first;
      const float* r = scratch + static_cast<std::ptrdiff_t>(y.index[t]) * mid_w;
      float w = y.weight[t] * ratio;
      for (int i = 0; i < mid_w; ++i) out[i] = r[i] * w;
      for (++t; t < first + taps; ++t) {
        r = scratch + static_cast<std::ptrdiff_t>(y.index[t]) * mid_w;
        w = y.weight[t] * ratio;
        for (int i = 0; i < mid_w; ++i) out[i] += r[i] * w;
      }
      return;
    }
    const float* rows[kMaxColumnTaps];
    float weights[kMaxColumnTaps];
    for (int t = 0; t < taps; ++t) {
      rows[t] = scratch + static_cast<std::ptrdiff_t>(y.index[first + t]) * mid_w;
      weights[t] = y.weight[first + t] * ratio;
    }
    if (mid_w < N) {
      column_scalar(rows, weights, taps, 0, mid_w, out);
      return;
    }
    switch (taps) {
      case 1: vectors<1>(rows, weights, taps, mid_w, out); break;
      case 2: vectors<2>(rows, weights, taps, mid_w, out); break;
      case 3: vectors<3>(rows, weights, taps, mid_w, out); break;
      case 4: vectors<4>(rows, weights, taps, mid_w, out); break;
      default: vectors<0>(rows, weights, taps, mid_w, out); break;
    }
  }
};

}  // namespace
}  // namespace ubd::resample_vector
