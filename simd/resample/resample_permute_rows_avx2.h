// The AVX2 permute row pass (simd/resample/resample_permute_plan.h with 8 lanes), shared by the
// resample kernel (simd/resample/resample_avx2.cpp) and the fused level pass
// (simd/resample/resample_avx2.cpp), which plan it once and run it over several planes.
// Include it after simd/lanes/fp_contract_off.h, from AVX2-flagged files only (internal
// linkage).
#pragma once

#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "simd/lanes/first_lanes_avx2.h"
#include "simd/resample/resample_permute_plan.h"

namespace ubd::avx2 {
namespace {

// ---- Permute row pass (simd/resample/resample_permute_plan.h with 8 lanes): per tap, the 16-sample
// window's two halves permuted (vpermps each) and blended by the index's bit 3.

constexpr int kRowBatch = 16;  // input rows per batch: each group's plan is loaded once per batch

// Lane k all ones when bit k of `bits` is set.
inline __m256 lanes_of(std::uint32_t bits) {
  const __m256i bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  return _mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(static_cast<int>(bits)), bit), bit));
}

// Input rows [0, rows) of `in` -> the outputs of one group in rows of `out`, the group's
// plan in registers. `whole_window`: the 16 samples from the group's base lie inside the row
// (plain loads; else masked to the window, which ends inside the row).
template <int kTaps>
void group_rows(const ResamplePermuteGroup& g, const ResamplePermuteTap* tap, bool whole_window, const float* in,
                std::ptrdiff_t in_stride, int rows, float* out, std::ptrdiff_t out_stride) {
  __m256i index[kTaps];
  __m256 weight[kTaps], high[kTaps], lanes[kTaps];
  for (int t = 0; t < kTaps; ++t) {
    index[t] = _mm256_load_si256(reinterpret_cast<const __m256i*>(tap[t].index));
    weight[t] = _mm256_load_ps(tap[t].weight);
    high[t] = _mm256_castsi256_ps(_mm256_slli_epi32(index[t], 28));  // blendv reads the sign bit
    lanes[t] = lanes_of(g.tap_lanes[t]);
  }
  const __m256i lo_lanes = first_lanes(g.window_len), hi_lanes = first_lanes(g.window_len - 8);
  const __m256i out_lanes = first_lanes(g.count);
  in += g.base;
  out += g.d_begin;
  for (int r = 0; r < rows; ++r, in += in_stride, out += out_stride) {
    const __m256 lo = whole_window ? _mm256_loadu_ps(in) : _mm256_maskload_ps(in, lo_lanes);
    const __m256 hi = whole_window ? _mm256_loadu_ps(in + 8) : _mm256_maskload_ps(in + 8, hi_lanes);
    auto samples = [&](int t) {
      return _mm256_blendv_ps(_mm256_permutevar8x32_ps(lo, index[t]), _mm256_permutevar8x32_ps(hi, index[t]), high[t]);
    };
    __m256 acc = _mm256_mul_ps(samples(0), weight[0]);
    for (int t = 1; t < kTaps; ++t)
      acc = _mm256_blendv_ps(acc, _mm256_add_ps(acc, _mm256_mul_ps(samples(t), weight[t])), lanes[t]);
    if (g.count == 8) _mm256_storeu_ps(out, acc);
    else _mm256_maskstore_ps(out, out_lanes, acc);
  }
}

void permute_rows(const float* in, std::ptrdiff_t in_stride, int src_len, int rows, const ResamplePermutePlan& p,
                  float* out, int mid_w) {
  for (int i = 0; i < p.groups; ++i) {
    const ResamplePermuteGroup& g = p.group[i];
    const ResamplePermuteTap* tap = p.tap + g.first_tap;
    const bool whole = g.base + 16 <= src_len;
    switch (g.taps) {
      case 1: group_rows<1>(g, tap, whole, in, in_stride, rows, out, mid_w); break;
      case 2: group_rows<2>(g, tap, whole, in, in_stride, rows, out, mid_w); break;
      case 3: group_rows<3>(g, tap, whole, in, in_stride, rows, out, mid_w); break;
      default: group_rows<kPermuteMaxTaps>(g, tap, whole, in, in_stride, rows, out, mid_w); break;
    }
  }
}

}  // namespace
}  // namespace ubd::avx2
