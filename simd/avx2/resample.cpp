// AVX2 separable resampling (the pyramid's imResample step): the scalar two-pass scheme of
// simd/scalar/resample.cpp, vectorised in both passes.
//
//  - Row pass: 8 consecutive outputs d at a time, for every input row. Each output has its
//    own taps; per block the taps are laid out as "tap t of lane d" vectors once (stack),
//    lanes with fewer taps are masked. Inputs are fetched either by an in-register
//    permute from a 16-sample window (when the block's taps fit in one, the usual case for
//    the pyramid's mild shrinks and for enlargements) or by a gather. Blocks of 1-4 taps
//    (every pyramid ratio) are unrolled with their taps in registers; a tap every lane has
//    needs no mask; the last block is moved back to end at the last output (no scalar tail).
//  - Column pass: 8 columns at a time, taps in order (1-4 unrolled), the running sum kept
//    in a register.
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
  alignas(32) std::int32_t upper[kMaxTaps][8];  // two windows: -1 where the tap is in the second
  bool all_active[kMaxTaps];                    // every lane has tap t: no blend needed
  int taps = 0;
};

enum class Fetch { kOneWindow, kTwoWindows, kGather };

inline __m256i load_lanes(const std::int32_t* p) { return _mm256_load_si256(reinterpret_cast<const __m256i*>(p)); }

// The block's taps, hoisted out of the row loop (kTaps > 0: that many, unrolled; 0: b.taps).
template <Fetch kFetch, int kTaps>
struct Taps {
  static constexpr int kSlots = kTaps > 0 ? kTaps : 1;
  __m256i index[kSlots], upper[kSlots], active[kSlots];
  __m256 weight[kSlots];
  bool all_active[kSlots];
  explicit Taps(const BlockTaps& b) {
    for (int t = 0; t < kTaps; ++t) {
      index[t] = load_lanes(b.index[t]);
      upper[t] = load_lanes(b.upper[t]);
      active[t] = load_lanes(b.active[t]);
      weight[t] = _mm256_load_ps(b.weight[t]);
      all_active[t] = b.all_active[t];
    }
  }
};

template <Fetch kFetch>
inline __m256 fetch(const float* in, __m256 w0, __m256 w1, __m256i index, __m256i upper) {
  if (kFetch == Fetch::kGather) return _mm256_i32gather_ps(in, index, 4);
  const __m256 lo = _mm256_permutevar8x32_ps(w0, index);
  if (kFetch == Fetch::kOneWindow) return lo;
  return _mm256_blendv_ps(lo, _mm256_permutevar8x32_ps(w1, index), _mm256_castsi256_ps(upper));
}

// One row of a block: per lane the first tap is a plain product and every further tap is
// added in order; lanes without that tap keep their sum untouched (adding 0 could turn -0
// into +0).
template <Fetch kFetch, int kTaps>
inline __m256 row_of_block(const float* in, int base, const BlockTaps& b, const Taps<kFetch, kTaps>& k) {
  __m256 w0 = _mm256_setzero_ps(), w1 = _mm256_setzero_ps();
  if (kFetch != Fetch::kGather) w0 = _mm256_loadu_ps(in + base);
  if (kFetch == Fetch::kTwoWindows) w1 = _mm256_loadu_ps(in + base + 8);
  if (kTaps > 0) {
    __m256 acc = _mm256_mul_ps(fetch<kFetch>(in, w0, w1, k.index[0], k.upper[0]), k.weight[0]);
    for (int t = 1; t < kTaps; ++t) {
      const __m256 sum = _mm256_add_ps(acc, _mm256_mul_ps(fetch<kFetch>(in, w0, w1, k.index[t], k.upper[t]), k.weight[t]));
      acc = k.all_active[t] ? sum : _mm256_blendv_ps(acc, sum, _mm256_castsi256_ps(k.active[t]));
    }
    return acc;
  }
  __m256 acc = _mm256_mul_ps(fetch<kFetch>(in, w0, w1, load_lanes(b.index[0]), load_lanes(b.upper[0])),
                             _mm256_load_ps(b.weight[0]));
  for (int t = 1; t < b.taps; ++t) {
    const __m256 sum = _mm256_add_ps(
        acc, _mm256_mul_ps(fetch<kFetch>(in, w0, w1, load_lanes(b.index[t]), load_lanes(b.upper[t])),
                           _mm256_load_ps(b.weight[t])));
    acc = b.all_active[t] ? sum : _mm256_blendv_ps(acc, sum, _mm256_castsi256_ps(load_lanes(b.active[t])));
  }
  return acc;
}

template <Fetch kFetch, int kTaps>
void rows_of_block(const float* src, std::ptrdiff_t src_stride, int rows, int base, const BlockTaps& b, float* out,
                   int out_stride) {
  const Taps<kFetch, kTaps> k(b);
  for (int r = 0; r < rows; ++r)
    _mm256_storeu_ps(out + static_cast<std::ptrdiff_t>(r) * out_stride,
                     row_of_block<kFetch, kTaps>(src + r * src_stride, base, b, k));
}

// The common tap counts unrolled (2-3 for the pyramid's shrinks by less than 2, 2 for the
// octave step and for enlargements), any other count looped.
template <Fetch kFetch>
void rows_of_block_any(const float* src, std::ptrdiff_t src_stride, int rows, int base, const BlockTaps& b,
                       float* out, int out_stride) {
  switch (b.taps) {
    case 1: return rows_of_block<kFetch, 1>(src, src_stride, rows, base, b, out, out_stride);
    case 2: return rows_of_block<kFetch, 2>(src, src_stride, rows, base, b, out, out_stride);
    case 3: return rows_of_block<kFetch, 3>(src, src_stride, rows, base, b, out, out_stride);
    case 4: return rows_of_block<kFetch, 4>(src, src_stride, rows, base, b, out, out_stride);
    default: return rows_of_block<kFetch, 0>(src, src_stride, rows, base, b, out, out_stride);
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

// Outputs [d0, d0 + 8) of every row.
void rows_block(const float* src, std::ptrdiff_t src_stride, const ResampleAxis& x, int rows, int d0, BlockTaps& b,
                float* scratch) {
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
    return;
  }
  // A 16-sample window that stays inside the row and holds every tap of the block.
  const int base = std::max(0, std::min(lo, x.src_len - 16));
  const Fetch fetch = x.src_len >= 16 && hi - base < 8    ? Fetch::kOneWindow
                      : x.src_len >= 16 && hi - base < 16 ? Fetch::kTwoWindows
                                                          : Fetch::kGather;
  const int offset = fetch == Fetch::kGather ? 0 : base;
  b.taps = taps;
  for (int t = 0; t < taps; ++t) b.all_active[t] = true;
  for (int l = 0; l < 8; ++l) {
    const int first = x.begin[d0 + l], count = x.begin[d0 + l + 1] - first;
    for (int t = 0; t < taps; ++t) {
      const bool on = t < count;
      const int index = on ? x.index[first + t] - offset : lo - offset;
      b.index[t][l] = fetch == Fetch::kTwoWindows ? index & 7 : index;
      b.upper[t][l] = index > 7 ? -1 : 0;
      b.weight[t][l] = on ? x.weight[first + t] : 0.0f;
      b.active[t][l] = on ? -1 : 0;
      if (!on) b.all_active[t] = false;
    }
  }
  float* out = scratch + d0;
  const int mid_w = x.dst_len;
  if (fetch == Fetch::kOneWindow)
    rows_of_block_any<Fetch::kOneWindow>(src, src_stride, rows, base, b, out, mid_w);
  else if (fetch == Fetch::kTwoWindows)
    rows_of_block_any<Fetch::kTwoWindows>(src, src_stride, rows, base, b, out, mid_w);
  else
    rows_of_block_any<Fetch::kGather>(src, src_stride, rows, base, b, out, mid_w);
}

void rows_pass(const float* src, std::ptrdiff_t src_stride, const ResampleAxis& x, int rows, float* scratch) {
  const int mid_w = x.dst_len;
  if (mid_w < 8) {
    rows_scalar(src, src_stride, x, rows, 0, mid_w, scratch);
    return;
  }
  BlockTaps b;
  // Blocks of 8 outputs; the last one is moved back to end at mid_w (it recomputes a few
  // outputs, with the same result).
  for (int d0 = 0; d0 < mid_w; d0 += 8) rows_block(src, src_stride, x, rows, std::min(d0, mid_w - 8), b, scratch);
}

// Output columns [0, 8 * (mid_w / 8)) of one output row: the weighted sum of `taps` rows
// in tap order (kTaps > 0: that many, unrolled). Returns the first column not done.
template <int kTaps>
int column_vectors(const float* const* rows, const float* weights, int taps, int mid_w, float* out) {
  const int n = kTaps > 0 ? kTaps : taps;
  __m256 w[kTaps > 0 ? kTaps : 1];
  for (int t = 0; t < kTaps; ++t) w[t] = _mm256_set1_ps(weights[t]);
  auto weight = [&](int t) { return kTaps > 0 ? w[t] : _mm256_set1_ps(weights[t]); };
  int i = 0;
  for (; i + 8 <= mid_w; i += 8) {
    __m256 acc = _mm256_mul_ps(_mm256_loadu_ps(rows[0] + i), weight(0));
    for (int t = 1; t < n; ++t) acc = _mm256_add_ps(acc, _mm256_mul_ps(_mm256_loadu_ps(rows[t] + i), weight(t)));
    _mm256_storeu_ps(out + i, acc);
  }
  return i;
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
    switch (taps) {
      case 1: i = column_vectors<1>(rows, weights, taps, mid_w, out); break;
      case 2: i = column_vectors<2>(rows, weights, taps, mid_w, out); break;
      case 3: i = column_vectors<3>(rows, weights, taps, mid_w, out); break;
      case 4: i = column_vectors<4>(rows, weights, taps, mid_w, out); break;
      default: i = column_vectors<0>(rows, weights, taps, mid_w, out); break;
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
