// The AVX-512 permute row pass (simd/resample/resample_permute_plan.h with 16 lanes), shared by the
// resample kernel (simd/resample/resample_avx512.cpp) and the fused level pass
// (simd/resample/resample_avx512.cpp), which plan it once and run it over several planes.
// Include it after simd/lanes/fp_contract_off.h, from AVX-512-flagged files only (internal
// linkage).
#pragma once

#include <cstddef>

#include "simd/lanes/first_lanes_avx512.h"
#include "simd/lanes/intrinsics_avx512.h"
#include "simd/resample/resample_permute_plan.h"

namespace ubd::avx512 {
namespace {

// Input rows the permute row pass resamples at a time (at least): each group's plan is
// loaded once per batch.
constexpr int kRowBatch = 16;

// Input rows [0, rows) of `in` -> the outputs of one group in rows of `out`. The group's
// permute indices, weights and masks stay in registers across the rows (loading them per
// row made the pass slower than the transposes it replaces: loads were the bottleneck).
template <int kTaps>
void group_rows(const ResamplePermuteGroup& g, const ResamplePermuteTap* tap, const float* in, std::ptrdiff_t in_stride,
                int rows, float* out, std::ptrdiff_t out_stride) {
  __m512i index[kTaps];
  __m512 weight[kTaps];
  __mmask16 lanes[kTaps];
  for (int t = 0; t < kTaps; ++t) {
    index[t] = _mm512_load_si512(tap[t].index);
    weight[t] = _mm512_load_ps(tap[t].weight);
    lanes[t] = static_cast<__mmask16>(g.tap_lanes[t]);
  }
  const __mmask16 lo_lanes = first_lanes(g.window_len), hi_lanes = first_lanes(g.window_len - 16);
  const __mmask16 out_lanes = first_lanes(g.count);
  in += g.base;
  out += g.d_begin;
  for (int r = 0; r < rows; ++r, in += in_stride, out += out_stride) {
    const __m512 lo = _mm512_maskz_loadu_ps(lo_lanes, in), hi = _mm512_maskz_loadu_ps(hi_lanes, in + 16);
    __m512 acc = _mm512_mul_ps(_mm512_permutex2var_ps(lo, index[0], hi), weight[0]);
    for (int t = 1; t < kTaps; ++t)
      acc = _mm512_mask_add_ps(acc, lanes[t], acc, _mm512_mul_ps(_mm512_permutex2var_ps(lo, index[t], hi), weight[t]));
    if (g.count == 16) _mm512_storeu_ps(out, acc);
    else _mm512_mask_storeu_ps(out, out_lanes, acc);
  }
}

// Input rows [0, rows) of `in` -> their x.dst_len outputs each, rows of `out` (mid_w apart).
// src_len is not needed here (the masked loads stay inside the plan's windows); it is taken
// for the shared schedules (simd/resample/resample_permute_passes.h).
void permute_rows(const float* in, std::ptrdiff_t in_stride, int /*src_len*/, int rows, const ResamplePermutePlan& p,
                  float* out, int mid_w) {
  for (int i = 0; i < p.groups; ++i) {
    const ResamplePermuteGroup& g = p.group[i];
    const ResamplePermuteTap* tap = p.tap + g.first_tap;
    switch (g.taps) {
      case 1: group_rows<1>(g, tap, in, in_stride, rows, out, mid_w); break;
      case 2: group_rows<2>(g, tap, in, in_stride, rows, out, mid_w); break;
      case 3: group_rows<3>(g, tap, in, in_stride, rows, out, mid_w); break;
      default: group_rows<kPermuteMaxTaps>(g, tap, in, in_stride, rows, out, mid_w); break;
    }
  }
}

}  // namespace
}  // namespace ubd::avx512
