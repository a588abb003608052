// Shared pieces of the vector resampling schedule (simd/resample/resample_vector.h): the lane policy
// every ISA provides and the scalar loops the schedule falls back to.
#pragma once

#include <cstddef>

#include "simd/channel_kernels.h"

namespace ubd::resample_vector {
// Internal linkage: each ISA's file compiles its own copy with its own instruction set
// flags (an inline function shared between them could be linked in its AVX2 build).
namespace {

// The lane policy L provides:
//   using V = <vector of floats>;  static constexpr int kLanes;
//   static V load(const float*);  static void store(float*, V);   (unaligned)
//   static V add(V, V);  static V mul(V, V);  static V splat(float);
//   static void load_transposed(const float* const (&rows)[kLanes], int j, V (&v)[kLanes]);
//       // v[s] lane k = rows[k][j + s]
//   static void store_transposed(V (&v)[kLanes], float* const (&rows)[kLanes], int j);
//       // rows[k][j + s] = v[s] lane k (v is clobbered)
//   static V halve(const float* p, V w0, V w1);
//       // lane i: p[2i] * w0 + p[2i + 1] * w1, the two products rounded, then their sum

// Samples the scalar kernel's row loop writes: outputs [d_begin, d_end) of row `in`.
inline void row_scalar(const float* in, const ResampleAxis& x, int d_begin, int d_end, float* out) {
  for (int d = d_begin; d < d_end; ++d) {
    int t = x.begin[d];
    const int end = x.begin[d + 1];
    float acc = in[x.index[t]] * x.weight[t];
    for (++t; t < end; ++t) acc += in[x.index[t]] * x.weight[t];
    out[d] = acc;
  }
}

// Columns [i_begin, i_end) of one output row: the scalar kernel's column loop.
inline void column_scalar(const float* const* rows, const float* weights, int taps, int i_begin, int i_end,
                          float* out) {
  for (int i = i_begin; i < i_end; ++i) {
    float acc = rows[0][i] * weights[0];
    for (int t = 1; t < taps; ++t) acc += rows[t][i] * weights[t];
    out[i] = acc;
  }
}

}  // namespace
}  // namespace ubd::resample_vector
