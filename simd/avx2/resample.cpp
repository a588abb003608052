// AVX2 separable resampling (the pyramid's imResample step): the scalar two-pass scheme of
// simd/scalar/resample.cpp, vectorised in both passes.
//
//  - Row pass: 8 consecutive outputs d at a time, for every input row. Each output has its
//    own taps; per block the taps are laid out as "tap t of lane d" vectors once (stack),
//    lanes with fewer taps are masked. Inputs are fetched either by an in-register
//    permute from a 16-sample window (when the block's taps fit in one, the usual case for
//    the pyramid's mild shrinks and for enlargements) or by a gather.
//  - Column pass: 8 columns at a time, taps in order, the running sum kept in a register.
// Bit-exact with scalar: per output the first tap is a plain product and every further
// tap is added in index order (masked lanes keep their sum untouched, they do not add 0,
// which could turn -0 into +0), no FMA.
#include "simd/avx2/fp_contract_off.h"  // first: see there

#include <immintrin.h>

#include <algorithm>

#include "simd/avx2/channel_kernels_avx2.h"
#include "simd/scalar/channel_scalar.h"

namespace ubd::avx2 {
namespace {

constexpr int kMaxTaps = 64;

struct BlockTaps {
  alignas(32) std::int32_t index[kMaxTaps][8];  // window-relative (permute) or absolute (gather)
  alignas(32) float weight[kMaxTaps][8];
  alignas(32) std::int32_t active[kMaxTaps][8];
  int taps = 0;
};

enum class Fetch { kOneWindow, kTwoWindows, kGather };

template <Fetch kFetch>
void rows_of_block(const float* src, std::ptrdiff_t src_stride, int rows, int base, const BlockTaps& b,
                   float* out, int out_stride) {
  const __m256i seven = _mm256_set1_epi32(7);
  for (int r = 0; r < rows; ++r) {
    const float* in = src + r * src_stride;
    __m256 w0 = _mm256_setzero_ps(), w1 = _mm256_setzero_ps();
    if (kFetch != Fetch::kGather) w0 = _mm256_loadu_ps(in + base);
    if (kFetch == Fetch::kTwoWindows) w1 = _mm256_loadu_ps(in + base + 8);
    auto fetch = [&](int t) {
      const __m256i idx = _mm256_load_si256(reinterpret_cast<const __m256i*>(b.index[t]));
      if (kFetch == Fetch::kGather) return _mm256_i32gather_ps(in, idx, 4);
      const __m256 lo = _mm256_permutevar8x32_ps(w0, idx);
      if (kFetch == Fetch::kOneWindow) return lo;
      const __m256 hi = _mm256_permutevar8x32_ps(w1, idx);
      return _mm256_blendv_ps(lo, hi, _mm256_castsi256_ps(_mm256_cmpgt_epi32(idx, seven)));
    };
    __m256 acc = _mm256_mul_ps(fetch(0), _mm256_load_ps(b.weight[0]));
    for (int t = 1; t < b.taps; ++t) {
      const __m256 sum = _mm256_add_ps(acc, _mm256_mul_ps(fetch(t), _mm256_load_ps(b.weight[t])));
      acc = _mm256_blendv_ps(acc, sum, _mm256_castsi256_ps(_mm256_load_si256(reinterpret_cast<const __m256i*>(b.active[t]))));
    }
    _mm256_storeu_ps(out + static_cast<std::ptrdiff_t>(r) * out_stride, acc);
  }
}

// Outputs [d_begin, d_end) of every row, exactly the scalar loop.
void rows_scalar(const float* src, std::ptrdiff_t src_stride, const ResampleAxis& x, int rows, int d_begin, int d_end,
                 float* scratch) {
  const int mid_w = x.dst_len;
  for (int r = 0; r < rows; ++r) {
    const float* in = src + r * src_stride;
    float* out = scratch + static_cast<std::ptrdiff_t>(r) * mid_w;
    for (int d = d_begin; d < d_end; ++d) {
      int t = x.begin[d];
      const int end = x.begin[d + 1];
      float acc = in[x.index[t]] * x.weight[t];
      for (++t; t < end; ++t) acc += in[x.index[t]] * x.weight[t];
      out[d] = acc;
    }
  }
}

void rows_pass(const float* src, std::ptrdiff_t src_stride, const ResampleAxis& x, int rows, float* scratch) {
  const int mid_w = x.dst_len;
  BlockTaps b;
  int d0 = 0;
  for (; d0 + 8 <= mid_w; d0 += 8) {
    int taps = 0, lo = x.src_len, hi = 0;
    for (int l = 0; l < 8; ++l) {
      const int first = x.begin[d0 + l], end = x.begin[d0 + l + 1];
      taps = std::max(taps, end - first);
      for (int t = first; t < end; ++t) {
        lo = std::min(lo, x.index[t]);
        hi = std::max(hi, x.index[t]);
      }
    }
    if (taps > kMaxTaps || taps < 1) {
      rows_scalar(src, src_stride, x, rows, d0, d0 + 8, scratch);
      continue;
    }
    // A 16-sample window that stays inside the row and holds every tap of the block.
    const int base = std::max(0, std::min(lo, x.src_len - 16));
    const Fetch fetch = x.src_len >= 16 && hi - base < 8    ? Fetch::kOneWindow
                        : x.src_len >= 16 && hi - base < 16 ? Fetch::kTwoWindows
                                                            : Fetch::kGather;
    const int offset = fetch == Fetch::kGather ? 0 : base;
    b.taps = taps;
    for (int l = 0; l < 8; ++l) {
      const int first = x.begin[d0 + l], count = x.begin[d0 + l + 1] - first;
      for (int t = 0; t < taps; ++t) {
        const bool on = t < count;
        b.index[t][l] = on ? x.index[first + t] - offset : lo - offset;
        b.weight[t][l] = on ? x.weight[first + t] : 0.0f;
        b.active[t][l] = on ? -1 : 0;
      }
    }
    float* out = scratch + d0;
    if (fetch == Fetch::kOneWindow)
      rows_of_block<Fetch::kOneWindow>(src, src_stride, rows, base, b, out, mid_w);
    else if (fetch == Fetch::kTwoWindows)
      rows_of_block<Fetch::kTwoWindows>(src, src_stride, rows, base, b, out, mid_w);
    else
      rows_of_block<Fetch::kGather>(src, src_stride, rows, base, b, out, mid_w);
  }
  if (d0 < mid_w) rows_scalar(src, src_stride, x, rows, d0, mid_w, scratch);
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
    for (; i + 8 <= mid_w; i += 8) {
      __m256 acc = _mm256_mul_ps(_mm256_loadu_ps(rows[0] + i), _mm256_set1_ps(weights[0]));
      for (int t = 1; t < taps; ++t)
        acc = _mm256_add_ps(acc, _mm256_mul_ps(_mm256_loadu_ps(rows[t] + i), _mm256_set1_ps(weights[t])));
      _mm256_storeu_ps(out + i, acc);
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

}  // namespace ubd::avx2
