// Row pass of the vector resampling schedule (simd/resample/resample_vector.h): input rows ->
// rows of x.dst_len samples in scratch (scratch row r at r * x.dst_len, as the scalar kernel).
//
// The axis is planned once per call (RowPlan), then rows are resampled on request, in
// order, by the fused driver:
//  - exact 2:1 shrink (every output d has taps 2d and 2d + 1, each tap position one weight
//    for the whole axis): one row at a time, N outputs per vector from 2N consecutive
//    samples split into even and odd ones (L::halve), no tables;
//  - any other axis: N rows at a time, one row per lane, so every lane has the same taps and
//    each output is a plain sequence of vector products and sums in the scalar order (no
//    per-lane masks, permutes or gathers). The axis is cut into runs of outputs whose taps
//    read at most kWindow consecutive samples (simd/resample/resample_row_chunks.h); per run the N
//    rows' samples are transposed into a stack window, the outputs computed N at a time and
//    transposed back into the N scratch rows. Where the tap table has room, a run's outputs
//    get the run's largest tap count (<= kMaxPadded) of taps each, the missing ones reading
//    the window's constant slot of 1.0 with weight -0.0: a product of -0, which leaves any
//    sum unchanged (x + -0 == x, also for x = +-0), so the unrolled loop needs no
//    per-output branch. Other runs read their taps from the axis as they are.
// Row groups past the last row are moved back to end at it (recomputing rows with the same
// values); fewer rows than N, and outputs reading more than a window, take the scalar loop.
#pragma once

#include <algorithm>
#include <cstddef>

#include "simd/channel_kernels.h"
#include "simd/resample/resample_axis_checks.h"
#include "simd/resample/resample_lanes.h"
#include "simd/resample/resample_row_chunks.h"

namespace ubd::resample_vector {
namespace {  // internal linkage, see resample_lanes.h

constexpr int kWindow = 512;        // input samples one run reads (transposed: 16 KB for 8 lanes)
constexpr int kMaxRuns = 64;        // runs of one plan (beyond: the rest of the axis is scalar)
constexpr int kTableBytes = 32768;  // padded taps of one plan
constexpr int kMaxPadded = 4;       // outputs with at most this many taps take the padded path

struct RowRun {
  int d_begin = 0, d_end = 0;
  int window_begin = 0, window_len = 0;  // window_len 0: outputs [d_begin, d_end) are scalar
  int slots = 0;                         // padded taps per output, 0: the axis' own taps
  int table = 0;                         // first padded slot in RowPlan::offset / weight
};

struct RowPlan {
  static constexpr int kTableSlots = static_cast<int>(kTableBytes / (sizeof(int) + sizeof(float)));
  bool halve = false;
  float w0 = 0, w1 = 0;  // the two weights of an exact 2:1 shrink
  int runs = 0;
  RowRun run[kMaxRuns];
  int offset[kTableSlots];  // window float of each padded slot (lanes * sample; window_len: the 1.0 slot)
  float weight[kTableSlots];
};

// lanes: the vector width; window offsets are stored in floats (lanes per sample).
inline void plan_rows(const ResampleAxis& x, int lanes, RowPlan* p) {
  p->halve = is_exact_halving(x);
  p->runs = 0;
  if (p->halve) {
    p->w0 = x.weight[0];
    p->w1 = x.weight[1];
    return;
  }
  // The usual case, an axis whose taps all fit one window, without the run planner.
  ResampleRowChunk whole;
  // (Flat loops: they vectorise.)
  int lo = x.src_len, hi = -1;
  for (int t = 0; t < x.begin[x.dst_len]; ++t) {
    lo = std::min(lo, x.index[t]);
    hi = std::max(hi, x.index[t]);
  }
  bool every_output_has_taps = true;
  for (int d = 0; d < x.dst_len; ++d) every_output_has_taps &= x.begin[d + 1] > x.begin[d];
  if (every_output_has_taps && hi - lo + 1 <= kWindow) whole = ResampleRowChunk{0, x.dst_len, lo, hi + 1};
  int used = 0;
  for (int d = 0; d < x.dst_len;) {
    RowRun& r = p->run[p->runs++];
    if (p->runs == kMaxRuns) {  // no room for more runs: the rest of the axis is scalar
      r = RowRun{d, x.dst_len, 0, 0, 0, 0};
      break;
    }
    const ResampleRowChunk c = d == 0 && whole.d_end > 0 ? whole
                                                         : resample_row_chunk(x, d, kWindow, x.begin[x.dst_len] + 1);
    if (c.d_end == d) {  // one output reading more than a window
      r = RowRun{d, d + 1, 0, 0, 0, 0};
      ++d;
      continue;
    }
    r = RowRun{c.d_begin, c.d_end, c.window_begin, c.window_end - c.window_begin, 0, used};
    int slots = 0;
    for (int o = c.d_begin; o < c.d_end; ++o) slots = std::max(slots, x.begin[o + 1] - x.begin[o]);
    const int count = c.d_end - c.d_begin;
    if (slots <= kMaxPadded && used + count * slots <= RowPlan::kTableSlots) {
      r.slots = slots;
      // Branch-free (tap counts vary irregularly): slot k reads tap min(k, n - 1), then
      // keeps it or becomes a padding tap.
      for (int o = c.d_begin; o < c.d_end; ++o) {
        const int first = x.begin[o], last = x.begin[o + 1] - 1;
        for (int k = 0; k < slots; ++k, ++used) {
          const int t = std::min(first + k, last);
          const bool real = first + k <= last;
          p->offset[used] = lanes * (real ? x.index[t] - c.window_begin : r.window_len);
          p->weight[used] = real ? x.weight[t] : -0.0f;
        }
      }
    }
    d = c.d_end;
  }
}

template <class L>
struct RowPass {
  using V = typename L::V;
  static constexpr int N = L::kLanes;

  // Window of one run (kWindow samples of N rows, + the constant slot of padded taps).
  struct Window {
    alignas(64) float v[(kWindow + 1) * N];
  };

  // Output o (run-relative) of a padded run: kSlots taps from the table.
  template <int kSlots>
  static V padded_output(const RowPlan& p, const RowRun& run, int o, const float* window) {
    const int s = run.table + o * kSlots;
    V acc = L::mul(L::load(window + p.offset[s]), L::splat(p.weight[s]));
    for (int k = 1; k < kSlots; ++k)
      acc = L::add(acc, L::mul(L::load(window + p.offset[s + k]), L::splat(p.weight[s + k])));
    return acc;
  }
  // Output o of an unpadded run: the axis' taps.
  static V axis_output(const ResampleAxis& x, const RowRun& run, int o, const float* window) {
    int t = x.begin[run.d_begin + o];
    const int end = x.begin[run.d_begin + o + 1];
    V acc = L::mul(L::load(window + N * (x.index[t] - run.window_begin)), L::splat(x.weight[t]));
    for (++t; t < end; ++t)
      acc = L::add(acc, L::mul(L::load(window + N * (x.index[t] - run.window_begin)), L::splat(x.weight[t])));
    return acc;
  }

  // Samples [begin, begin + len) of rows in[0..N) as vectors "sample j of rows 0..N-1".
  static void transpose_in(const float* const (&in)[N], int begin, int len, float* window) {
    int j = 0;
    for (; j + N <= len; j += N) {
      V v[N];
      L::load_transposed(in, begin + j, v);
      for (int k = 0; k < N; ++k) L::store(window + N * (j + k), v[k]);
    }
    for (; j < len; ++j)
      for (int k = 0; k < N; ++k) window[N * j + k] = in[k][begin + j];
  }

  // The run's outputs for rows in[0..N) -> out[0..N) (kSlots > 0: padded).
  template <int kSlots>
  static void run_rows(const ResampleAxis& x, const RowPlan& p, const RowRun& run, const float* window,
                       float* const (&out)[N]) {
    auto output = [&](int o) {
      return kSlots > 0 ? padded_output<kSlots>(p, run, o, window) : axis_output(x, run, o, window);
    };
    const int count = run.d_end - run.d_begin;
    if (count < N) {
      for (int o = 0; o < count; ++o) {
        alignas(64) float lanes[N];
        L::store(lanes, output(o));
        for (int k = 0; k < N; ++k) out[k][run.d_begin + o] = lanes[k];
      }
      return;
    }
    // N outputs at a time; the last group moved back to end with the run.
    for (int o = 0; o < count; o += N) {
      const int g = o + N <= count ? o : count - N;
      V v[N];
      for (int k = 0; k < N; ++k) v[k] = output(g + k);
      L::store_transposed(v, out, run.d_begin + g);
    }
  }

  // Rows [r0, r0 + N) through every run.
  static void row_group(const float* src, std::ptrdiff_t src_stride, const ResampleAxis& x, const RowPlan& p, int r0,
                        Window& w, float* scratch) {
    const int mid_w = x.dst_len;
    const float* in[N];
    float* out[N];
    for (int k = 0; k < N; ++k) {
      in[k] = src + (r0 + k) * src_stride;
      out[k] = scratch + static_cast<std::ptrdiff_t>(r0 + k) * mid_w;
    }
    for (int i = 0; i < p.runs; ++i) {
      const RowRun& run = p.run[i];
      if (run.window_len == 0) {
        for (int k = 0; k < N; ++k) row_scalar(in[k], x, run.d_begin, run.d_end, out[k]);
        continue;
      }
      transpose_in(in, run.window_begin, run.window_len, w.v);
      if (run.slots > 0) L::store(w.v + N * run.window_len, L::splat(1.0f));
      switch (run.slots) {
        case 1: run_rows<1>(x, p, run, w.v, out); break;
        case 2: run_rows<2>(x, p, run, w.v, out); break;
        case 3: run_rows<3>(x, p, run, w.v, out); break;
        case 4: run_rows<4>(x, p, run, w.v, out); break;
        default: run_rows<0>(x, p, run, w.v, out); break;
      }
    }
  }

  // One row of an exact 2:1 shrink.
  static void halve_row(const float* in, const ResampleAxis& x, const RowPlan& p, float* out) {
    const int mid_w = x.dst_len;
    if (mid_w < N) {
      row_scalar(in, x, 0, mid_w, out);
      return;
    }
    const V w0 = L::splat(p.w0), w1 = L::splat(p.w1);
    int d = 0;
    for (; d + N <= mid_w; d += N) L::store(out + d, L::halve(in + 2 * d, w0, w1));
    if (d < mid_w) L::store(out + mid_w - N, L::halve(in + 2 * (mid_w - N), w0, w1));
  }

  // Resamples rows from `done` until at least `need` (of `rows` input rows) are in scratch;
  // returns the new count of rows done.
  static int advance(const float* src, std::ptrdiff_t src_stride, const ResampleAxis& x, const RowPlan& p, int rows,
                     int done, int need, Window& w, float* scratch) {
    const int mid_w = x.dst_len;
    if (p.halve) {
      for (; done < need; ++done)
        halve_row(src + done * src_stride, x, p, scratch + static_cast<std::ptrdiff_t>(done) * mid_w);
      return done;
    }
    if (rows < N) {
      for (; done < need; ++done)
        row_scalar(src + done * src_stride, x, 0, mid_w, scratch + static_cast<std::ptrdiff_t>(done) * mid_w);
      return done;
    }
    for (; done < need; done += N) {
      const int r0 = std::min(done, rows - N);
      row_group(src, src_stride, x, p, r0, w, scratch);
      done = r0;
    }
    return std::min(done, rows);
  }
};

}  // namespace
}  // namespace ubd::resample_vector
