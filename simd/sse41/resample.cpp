// SSE4.1 separable resampling (the pyramid's imResample step): the scalar two-pass scheme of
// simd/scalar/resample.cpp.
//
//  - Row pass: 4 input rows at a time, one row per lane (simd/resample_row_chunks.h): the
//    input samples a run of outputs reads are transposed 4 x 4 into a stack window, each
//    output is then the sum of its taps' vector products with the broadcast weights, and
//    every 4 outputs are transposed back into the 4 scratch rows (outputs with fewer taps
//    than the run's largest count padded with exact no-op taps, see RunTaps, so the tap
//    loop is unrolled and branch-free). Every lane has the same taps, so no masks are
//    needed (SSE4.1 has neither a gather nor a variable float permute for the
//    per-output-lane scheme of the AVX2 kernel). Rows beyond a multiple of
//    4 and outputs that need a larger window go through the scalar loop.
//  - Column pass: 4 columns at a time, taps in order, the running sum kept in a register.
// Bit-exact with scalar: per output the first tap is a plain product and every further tap
// is added in index order, no FMA.
#include "simd/sse41/fp_contract_off.h"  // first: see there

#include <smmintrin.h>

#include <algorithm>

#include "simd/sse41/channel_kernels_sse41.h"
#include "simd/resample_row_chunks.h"
#include "simd/scalar/channel_scalar.h"

namespace ubd::sse41 {
namespace {

constexpr int kMaxTaps = 64;
constexpr int kWindow = 512;      // input samples of one output run (8 KB transposed)
constexpr int kChunkTaps = 1024;  // taps of one output run (16 KB of broadcast weights)

// Rows [r_begin, r_end), outputs [d_begin, d_end): exactly the scalar loop.
void rows_scalar(const float* src, std::ptrdiff_t src_stride, const ResampleAxis& x, int r_begin, int r_end,
                 int d_begin, int d_end, float* scratch) {
  const int mid_w = x.dst_len;
  for (int r = r_begin; r < r_end; ++r) {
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

constexpr int kMaxPadded = 4;  // outputs with at most this many taps take the unrolled path

// The taps of one output run, ready for the transposed window: sample offsets (in floats,
// 4 per sample) and weights broadcast to 4 lanes. When every output of the run has at most
// kMaxPadded taps, each gets `slots` of them (the run's largest count): the missing ones
// read the window's constant slot of 1.0 with weight -0.0, a product of -0 that leaves
// any sum unchanged (x + -0 == x, also for x = +-0), so the unrolled fixed-count loop
// gives the scalar sums without per-output branches.
struct RunTaps {
  alignas(16) float weight[kChunkTaps * 4];
  int offset[kChunkTaps];
  int slots = 0;  // 0: no padding, the taps in axis order
};

// Samples [begin, end) of rows in[0..3] as 4-lane vectors "sample j of rows 0..3".
void transpose_window(const float* const in[4], int begin, int end, float* window) {
  int j = begin;
  for (; j + 4 <= end; j += 4) {
    __m128 r0 = _mm_loadu_ps(in[0] + j), r1 = _mm_loadu_ps(in[1] + j), r2 = _mm_loadu_ps(in[2] + j),
           r3 = _mm_loadu_ps(in[3] + j);
    _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
    float* w = window + 4 * (j - begin);
    _mm_store_ps(w, r0);
    _mm_store_ps(w + 4, r1);
    _mm_store_ps(w + 8, r2);
    _mm_store_ps(w + 12, r3);
  }
  for (; j < end; ++j)
    for (int k = 0; k < 4; ++k) window[4 * (j - begin) + k] = in[k][j];
}

inline __m128 tap_product(const RunTaps& taps, int t, const float* window) {
  return _mm_mul_ps(_mm_load_ps(window + taps.offset[t]), _mm_load_ps(taps.weight + 4 * t));
}

// Output i of the run (kSlots > 0: padded, unrolled; 0: the axis' own tap list).
template <int kSlots>
inline __m128 output_of(const ResampleAxis& x, int d_begin, int i, int tap0, const RunTaps& taps,
                        const float* window) {
  if (kSlots > 0) {
    const int t = i * kSlots;
    __m128 acc = tap_product(taps, t, window);
    for (int k = 1; k < kSlots; ++k) acc = _mm_add_ps(acc, tap_product(taps, t + k, window));
    return acc;
  }
  int t = x.begin[d_begin + i] - tap0;
  const int end = x.begin[d_begin + i + 1] - tap0;
  __m128 acc = tap_product(taps, t, window);
  for (++t; t < end; ++t) acc = _mm_add_ps(acc, tap_product(taps, t, window));
  return acc;
}

// Outputs of `run` for rows [r0, r0 + 4).
template <int kSlots>
void rows_of_run(const float* src, std::ptrdiff_t src_stride, const ResampleAxis& x, const ResampleRowChunk& run,
                 int r0, const RunTaps& taps, float* window, float* scratch) {
  const int mid_w = x.dst_len;
  const float* in[4];
  float* out[4];
  for (int k = 0; k < 4; ++k) {
    in[k] = src + (r0 + k) * src_stride;
    out[k] = scratch + static_cast<std::ptrdiff_t>(r0 + k) * mid_w;
  }
  transpose_window(in, run.window_begin, run.window_end, window);
  const int tap0 = x.begin[run.d_begin];
  const int count = run.d_end - run.d_begin;
  float* out0 = out[0] + run.d_begin;
  float* out1 = out[1] + run.d_begin;
  float* out2 = out[2] + run.d_begin;
  float* out3 = out[3] + run.d_begin;
  if (count < 4) {
    for (int i = 0; i < count; ++i) {
      alignas(16) float lanes[4];
      _mm_store_ps(lanes, output_of<kSlots>(x, run.d_begin, i, tap0, taps, window));
      out0[i] = lanes[0];
      out1[i] = lanes[1];
      out2[i] = lanes[2];
      out3[i] = lanes[3];
    }
    return;
  }
  // Groups of 4 outputs; the last one is moved back to end with the run (recomputing a few
  // outputs identically).
  for (int i = 0; i < count; i += 4) {
    const int g = i + 4 <= count ? i : count - 4;
    __m128 v0 = output_of<kSlots>(x, run.d_begin, g, tap0, taps, window);
    __m128 v1 = output_of<kSlots>(x, run.d_begin, g + 1, tap0, taps, window);
    __m128 v2 = output_of<kSlots>(x, run.d_begin, g + 2, tap0, taps, window);
    __m128 v3 = output_of<kSlots>(x, run.d_begin, g + 3, tap0, taps, window);
    _MM_TRANSPOSE4_PS(v0, v1, v2, v3);
    _mm_storeu_ps(out0 + g, v0);
    _mm_storeu_ps(out1 + g, v1);
    _mm_storeu_ps(out2 + g, v2);
    _mm_storeu_ps(out3 + g, v3);
  }
}

// Lays out the run's taps (padded when they fit, see RunTaps).
void prepare_run(const ResampleAxis& x, const ResampleRowChunk& run, RunTaps* taps) {
  const int tap0 = x.begin[run.d_begin], count = run.d_end - run.d_begin;
  const int window_len = run.window_end - run.window_begin;
  int slots = 0;
  for (int d = run.d_begin; d < run.d_end; ++d) slots = std::max(slots, x.begin[d + 1] - x.begin[d]);
  taps->slots = slots <= kMaxPadded && count * slots <= kChunkTaps ? slots : 0;
  if (taps->slots == 0) {
    for (int t = tap0; t < x.begin[run.d_end]; ++t) {
      taps->offset[t - tap0] = 4 * (x.index[t] - run.window_begin);
      _mm_store_ps(taps->weight + 4 * (t - tap0), _mm_set1_ps(x.weight[t]));
    }
    return;
  }
  for (int i = 0; i < count; ++i) {
    const int first = x.begin[run.d_begin + i], n = x.begin[run.d_begin + i + 1] - first;
    for (int k = 0; k < slots; ++k) {
      const int slot = i * slots + k;
      taps->offset[slot] = k < n ? 4 * (x.index[first + k] - run.window_begin) : 4 * window_len;
      _mm_store_ps(taps->weight + 4 * slot, _mm_set1_ps(k < n ? x.weight[first + k] : -0.0f));
    }
  }
}

void rows_pass(const float* src, std::ptrdiff_t src_stride, const ResampleAxis& x, int rows, float* scratch) {
  const int mid_w = x.dst_len;
  const int vector_rows = rows / 4 * 4;
  alignas(16) float window[(kWindow + 1) * 4];  // + the constant slot of padded taps
  RunTaps taps;
  for (int d = 0; d < mid_w;) {
    const ResampleRowChunk run = resample_row_chunk(x, d, kWindow, kChunkTaps);
    if (run.d_end == d) {  // one output reading more than the window holds
      rows_scalar(src, src_stride, x, 0, rows, d, d + 1, scratch);
      ++d;
      continue;
    }
    prepare_run(x, run, &taps);
    _mm_store_ps(window + 4 * (run.window_end - run.window_begin), _mm_set1_ps(1.0f));
    for (int r0 = 0; r0 < vector_rows; r0 += 4) {
      switch (taps.slots) {
        case 1: rows_of_run<1>(src, src_stride, x, run, r0, taps, window, scratch); break;
        case 2: rows_of_run<2>(src, src_stride, x, run, r0, taps, window, scratch); break;
        case 3: rows_of_run<3>(src, src_stride, x, run, r0, taps, window, scratch); break;
        case 4: rows_of_run<4>(src, src_stride, x, run, r0, taps, window, scratch); break;
        default: rows_of_run<0>(src, src_stride, x, run, r0, taps, window, scratch); break;
      }
    }
    rows_scalar(src, src_stride, x, vector_rows, rows, run.d_begin, run.d_end, scratch);
    d = run.d_end;
  }
}

// Output columns [0, 4 * (mid_w / 4)) of one output row: the weighted sum of `taps` rows
// in tap order (kTaps > 0: that many, unrolled). Returns the first column not done.
template <int kTaps>
int column_vectors(const float* const* rows, const float* weights, int taps, int mid_w, float* out) {
  const int n = kTaps > 0 ? kTaps : taps;
  __m128 w[kTaps > 0 ? kTaps : 1];
  for (int t = 0; t < kTaps; ++t) w[t] = _mm_set1_ps(weights[t]);
  auto weight = [&](int t) { return kTaps > 0 ? w[t] : _mm_set1_ps(weights[t]); };
  int i = 0;
  for (; i + 4 <= mid_w; i += 4) {
    __m128 acc = _mm_mul_ps(_mm_loadu_ps(rows[0] + i), weight(0));
    for (int t = 1; t < n; ++t) acc = _mm_add_ps(acc, _mm_mul_ps(_mm_loadu_ps(rows[t] + i), weight(t)));
    _mm_storeu_ps(out + i, acc);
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

}  // namespace ubd::sse41
