// The questions the vector resampling kernels ask of a call before choosing a schedule:
// whether it has any output, whether an axis is an exact 2:1 shrink (the halving paths),
// and whether two planes share memory (the schedules that write outputs while inputs are
// still to be read must then give way). Shared by simd/resample/resample_vector.h, resample_rows.h,
// the AVX-512 halving and the fused level passes.
#pragma once

#include <cstddef>
#include <cstdint>

#include "simd/channel_kernels.h"

namespace ubd::resample_vector {
namespace {  // internal linkage, see simd/resample/resample_lanes.h

inline bool has_no_output(const ResampleAxis& x, const ResampleAxis& y) {
  return x.dst_len <= 0 || y.src_len <= 0 || y.dst_len <= 0;
}

// True when output d has taps 2d, 2d + 1 with the weights of output 0, for every d.
inline bool is_exact_halving(const ResampleAxis& x) {
  if (x.dst_len <= 0 || 2 * x.dst_len > x.src_len || x.begin[1] != 2) return false;
  const float w0 = x.weight[0], w1 = x.weight[1];
  for (int d = 0; d < x.dst_len; ++d) {
    const int t = x.begin[d];
    if (t != 2 * d || x.begin[d + 1] != t + 2 || x.index[t] != 2 * d || x.index[t + 1] != 2 * d + 1 ||
        x.weight[t] != w0 || x.weight[t + 1] != w1)
      return false;
  }
  return true;
}

// True when the bytes of [a, a + a_len) and [b, b + b_len) intersect.
inline bool overlaps(const float* a, std::size_t a_len, const float* b, std::size_t b_len) {
  const std::uintptr_t a0 = reinterpret_cast<std::uintptr_t>(a), b0 = reinterpret_cast<std::uintptr_t>(b);
  return a0 < b0 + b_len * sizeof(float) && b0 < a0 + a_len * sizeof(float);
}

// Floats from a plane's first sample to its last: `rows` rows of `width`, `stride` apart.
inline std::size_t plane_floats(std::ptrdiff_t stride, int width, int rows) {
  if (rows <= 0) return 0;
  return static_cast<std::size_t>(stride) * static_cast<std::size_t>(rows - 1) + static_cast<std::size_t>(width);
}

}  // namespace
}  // namespace ubd::resample_vector
