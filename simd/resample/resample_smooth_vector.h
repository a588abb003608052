// The fused level pass of the vector ISAs (ChannelKernels::resample_smooth, radius 1): one
// plane resampled and post-smoothed in one sweep down its rows, the resampled samples never
// stored. Instantiated by the AVX2 and AVX-512 resample_smooth.cpp files with their lane
// policy; include it after simd/lanes/fp_contract_off.h, and only from those files.
//
// Bit-exact with the composition that specifies the entry (resample, then conv_tri radius 1;
// see simd/resample/resample_scalar.cpp and simd/channels/smoothing/conv_tri_scalar.cpp): per element the same
// operations in the same order, only the schedule differs. Output row d of the resample is
// made by its column pass (the taps' scratch rows, weights times the ratio: first a
// product, then each further tap added in order, as simd/resample/resample_columns.h), one vector
// of N columns at a time, and each vector goes straight into the triangle filter's row
// step, t = (1/16) * ((s[x-1] + 2 s[x]) + s[x+1]), in registers: its neighbours come from
// lane shifts of the previous and next vectors, and at the row's ends from one permute
// that repeats the first or last sample (the symmetric border, x[-1] = x[0], x[w] =
// x[w-1]). t goes into a ring of three rows, and the same step emits the filter's output
// row d - 1, (t[d-2] + 2 t[d-1]) + t[d] (the rows reflected at the top and bottom). A row's
// last vector is masked to the row (loads, and the stores into dst).
//
// What this saves against the composition (BM_LevelPass against BM_LevelPassComposed in
// bench/channels_bench.cpp): the resampled plane's store and reload, the filter's scalar
// border columns and its overlapping last vector per row, and the stalls of vector loads
// that span two recent stores (the filter read its rows one sample off the stores that
// wrote them).
//
// The lane policy L provides, besides simd/resample/resample_lanes.h's load/store/add/mul/splat:
//   static V add_twice(V a, V b);                 // a + 2 * b, rounded as the two operations
//   template <int K> static V shift(V a, V b);    // lanes K .. K + N - 1 of a:b
//   using Index = ...;  static Index indices(const std::int32_t* lanes);  // N lane numbers
//   static V permute(V v, Index i);               // lane k = v lane i[k]
//   using Tail = ...;  static Tail tail_lanes(int n);  // the first n lanes, 1 <= n <= N
//   static V load_tail(const float* p, Tail);          // the other lanes 0, not read
//   static void store_tail(float* p, V v, Tail);
//
// The row pass is the caller's (advance_rows, as in resample_vector::fused_passes): the ISA
// files plan their permute row pass once per level and run it over every plane
// (resample_smooth_planes()).
//
// Refused (fits(), dst_overlaps_src(): the caller runs the composition instead): rows wider
// than the ring (kMaxRingFloats), outputs of more than resample_vector::kMaxColumnTaps
// column taps, and any dst plane sharing memory with a src plane (this pass writes output
// row d - 1 while later input rows are still to be row-resampled; the composition does not).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "simd/channel_kernels.h"
#include "simd/resample/resample_axis_checks.h"
#include "simd/resample/resample_columns.h"
#include "simd/resample/resample_permute_plan.h"

namespace ubd::resample_smooth_vector {
namespace {  // internal linkage, see simd/resample/resample_lanes.h

// Column taps of one output row (more: not fused), the column pass' stack bound.
constexpr int kMaxTaps = resample_vector::kMaxColumnTaps;
constexpr int kMaxRingFloats = 1024;  // widest plane fused (its ring is on the stack, 12 KB)

// Whether resample_smooth_plane() takes these axes (else the caller runs the composition).
inline bool fits(const ResampleAxis& x, const ResampleAxis& y) {
  if (x.dst_len <= 0 || x.dst_len > kMaxRingFloats || y.dst_len <= 0 || y.src_len <= 0) return false;
  for (int d = 0; d < y.dst_len; ++d)
    if (y.begin[d + 1] - y.begin[d] < 1 || y.begin[d + 1] - y.begin[d] > kMaxTaps) return false;
  return true;
}

// True when some dst plane shares memory with some src plane.
inline bool dst_overlaps_src(const float* const* src, std::ptrdiff_t src_stride, float* const* dst,
                             std::ptrdiff_t dst_stride, int planes, const ResampleAxis& x, const ResampleAxis& y) {
  const std::size_t src_floats = resample_vector::plane_floats(src_stride, x.src_len, y.src_len);
  const std::size_t dst_floats = resample_vector::plane_floats(dst_stride, x.dst_len, y.dst_len);
  for (int d = 0; d < planes; ++d)
    for (int s = 0; s < planes; ++s)
      if (resample_vector::overlaps(src[s], src_floats, dst[d], dst_floats)) return true;
  return false;
}

// Whether a fused ISA's pass may take the call at all (else it runs the composition): radius 1,
// some output, x not an exact 2:1 shrink (the ISA resample's own schedule), fits(), no overlap.
// The permute plan may still refuse x.
inline bool may_fuse(const float* const* src, std::ptrdiff_t src_stride, float* const* dst, std::ptrdiff_t dst_stride,
                     int planes, const ResampleAxis& x, const ResampleAxis& y, int radius) {
  return radius == 1 && !resample_vector::has_no_output(x, y) && !resample_vector::is_exact_halving(x) && fits(x, y) &&
         !dst_overlaps_src(src, src_stride, dst, dst_stride, planes, x, y);
}

template <class L>
struct Fused {
  using V = typename L::V;
  static constexpr int N = L::kLanes;

  // What the rows of one width share: vectors per row, the last one's lanes, and the
  // permutes of the border vectors.
  struct Row {
    int vectors;
    typename L::Tail last;
    typename L::Index left, right;  // lane k: k - 1 (0 for k = 0); k + 1 (the last sample at most)
    explicit Row(int width) {
      vectors = (width + N - 1) / N;
      const int last_lanes = width - (vectors - 1) * N;
      last = L::tail_lanes(last_lanes);
      std::int32_t l[N], r[N];
      for (int k = 0; k < N; ++k) {
        l[k] = k > 0 ? k - 1 : 0;
        r[k] = std::min(k + 1, last_lanes - 1);
      }
      left = L::indices(l);
      right = L::indices(r);
    }
  };

  // One resampled row (its taps' scratch rows and weights) -> its filtered row t, and,
  // unless out is null, the output row (prev + 2 cur) + t.
  template <int kTaps>
  static void row(const Row& shape, const float* const* rows, const float* weights, int taps, float* t,
                  const float* prev, const float* cur, float* out) {
    const int n = kTaps > 0 ? kTaps : taps;
    V w[kTaps > 0 ? kTaps : 1];
    for (int i = 0; i < kTaps; ++i) w[i] = L::splat(weights[i]);
    auto weight = [&](int i) { return kTaps > 0 ? w[i] : L::splat(weights[i]); };
    const int last = shape.vectors - 1;
    auto samples = [&](int v) {  // resampled samples v*N ..
      const int x = v * N;
      auto load = [&](const float* p) { return v == last ? L::load_tail(p + x, shape.last) : L::load(p + x); };
      V acc = L::mul(load(rows[0]), weight(0));
      for (int i = 1; i < n; ++i) acc = L::add(acc, L::mul(load(rows[i]), weight(i)));
      return acc;
    };
    const V norm = L::splat(1.0f / 16);
    auto emit = [&](int v, V left, V centre, V right) {
      const int x = v * N;
      const V filtered = L::mul(norm, L::add(L::add_twice(left, centre), right));
      L::store(t + x, filtered);
      if (out == nullptr) return;
      const V o = L::add(L::add_twice(L::load(prev + x), L::load(cur + x)), filtered);
      if (v == last) L::store_tail(out + x, o, shape.last);
      else L::store(out + x, o);
    };
    V centre = samples(0);
    V left = L::permute(centre, shape.left);
    for (int v = 0; v < last; ++v) {
      const V next = samples(v + 1);
      emit(v, left, centre, L::template shift<1>(centre, next));
      left = L::template shift<N - 1>(centre, next);
      centre = next;
    }
    emit(last, left, centre, L::permute(centre, shape.right));
  }

  // The output row of the last filtered row: (prev + 2 cur) + cur.
  static void last_row(const Row& shape, const float* prev, const float* cur, float* out) {
    for (int v = 0; v < shape.vectors; ++v) {
      const int x = v * N;
      const V c = L::load(cur + x);
      const V o = L::add(L::add_twice(L::load(prev + x), c), c);
      if (v == shape.vectors - 1) L::store_tail(out + x, o, shape.last);
      else L::store(out + x, o);
    }
  }
};

// dst = conv_tri(ratio * resample(src), 1) for one plane whose scratch rows
// advance_rows(done, need) row-resamples (see resample_vector::fused_passes); the axes
// must fit(). dst must not overlap the plane's source.
template <class L, class AdvanceRows>
void resample_smooth_plane(const ResampleAxis& x, const ResampleAxis& y, float ratio, float* dst,
                           std::ptrdiff_t dst_stride, const float* resample_scratch, AdvanceRows&& advance_rows) {
  using F = Fused<L>;
  const int width = x.dst_len, height = y.dst_len;
  const typename F::Row shape(width);
  alignas(64) float ring[3][kMaxRingFloats + 16];  // t of row j in ring[j % 3] (a whole last vector)
  auto slot = [&](int j) { return ring[j % 3]; };
  const float* rows[kMaxTaps];
  float weights[kMaxTaps];
  int done = 0;
  for (int d = 0; d < height; ++d) {
    const int first = y.begin[d], taps = y.begin[d + 1] - first;
    int need = 0;
    for (int i = 0; i < taps; ++i) {
      rows[i] = resample_scratch + static_cast<std::ptrdiff_t>(y.index[first + i]) * width;
      weights[i] = y.weight[first + i] * ratio;
      need = std::max(need, y.index[first + i] + 1);
    }
    if (need > done) done = advance_rows(done, need);
    // Row d filtered into slot d; output row d - 1 from slots d - 2 (reflected: 0), d - 1 and it.
    float* out = d > 0 ? dst + (d - 1) * dst_stride : nullptr;
    const float* prev = slot(d > 1 ? d - 2 : 0);
    const float* cur = slot(d > 0 ? d - 1 : 0);
    switch (taps) {
      case 1: F::template row<1>(shape, rows, weights, taps, slot(d), prev, cur, out); break;
      case 2: F::template row<2>(shape, rows, weights, taps, slot(d), prev, cur, out); break;
      case 3: F::template row<3>(shape, rows, weights, taps, slot(d), prev, cur, out); break;
      case 4: F::template row<4>(shape, rows, weights, taps, slot(d), prev, cur, out); break;
      default: F::template row<0>(shape, rows, weights, taps, slot(d), prev, cur, out); break;
    }
  }
  const int last = height - 1;
  F::last_row(shape, slot(last > 0 ? last - 1 : 0), slot(last), dst + last * dst_stride);
}

// Every plane through resample_smooth_plane(), the scratch rows made by
// row_pass(in, count, out): `count` rows of the plane's source from `in` on -> scratch rows
// from `out` on (the ISA's permute row pass, planned once for the call), at least `batch`
// rows at a time while rows remain.
template <class L, class RowPass>
void resample_smooth_planes(const float* const* src, std::ptrdiff_t src_stride, float* const* dst,
                            std::ptrdiff_t dst_stride, int plane_count, const ResampleAxis& x, const ResampleAxis& y,
                            const float* ratio, float* resample_scratch, int batch, RowPass&& row_pass) {
  const int mid_w = x.dst_len, rows = y.src_len;
  for (int p = 0; p < plane_count; ++p) {
    const float* in = src[p];
    resample_smooth_plane<L>(x, y, ratio[p], dst[p], dst_stride, resample_scratch, [&](int done, int need) {
      const int count = permute_rows_next(done, need, rows, batch);
      row_pass(in + done * src_stride, count, resample_scratch + static_cast<std::ptrdiff_t>(done) * mid_w);
      return done + count;
    });
  }
}

}  // namespace
}  // namespace ubd::resample_smooth_vector
