// Radius 1 of the vector triangle filter (simd/channels/smoothing/conv_tri_vector.h): one pass, rows filtered
// into a ring of three rows, fused with the column sum.
#pragma once

#include <cstddef>

#include "simd/channel_kernels.h"
#include "simd/channels/smoothing/conv_tri_lanes.h"

namespace ubd::conv_tri_vector {
namespace {  // internal linkage, see conv_tri_lanes.h

template <class L>
struct Radius1 {
  using V = typename L::V;
  static constexpr float kCentre = 2, kNorm = 1.0f / 16;

  // t[x] of row s (any x, reflected taps).
  static float row_at(const float* s, int x, int width) {
    const float left = s[x > 0 ? x - 1 : 0], right = s[x + 1 < width ? x + 1 : width - 1];
    return kNorm * (left + kCentre * s[x] + right);
  }
  static V row_vec(V left, V centre, V right, V norm) {
    return L::mul(norm, L::add(L::add_twice(left, centre), right));
  }

  // The vectors of a row, covering [1, width - 1): x = 1, 1 + N, ... while x + N <= width - 1,
  // then one tail vector at width - 1 - N (overlapping the previous one). Calls
  // body(x, ring_x, s[x-1 ..], s[x ..], s[x+1 ..]), where ring_x is the position of the
  // vector in the ring rows: x, and for the tail vector `tail`, an area of its own beyond
  // the row where there is room. (A vector load of a ring row must read what exactly one
  // recent store wrote: a load spanning two recent stores, as the overlapping tail makes
  // them, cannot be forwarded from the stores and waits for them.)
  // Unaligned loads that straddle cache lines are slow: while the next vector lies inside
  // the row, each step loads one vector and shifts the other two taps out of it and the
  // previous one; the last vectors load all three.
  template <class Body>
  static bool row_vectors(const float* s, int width, int tail, Body body) {
    constexpr int N = L::kLanes;
    const int end = width - 1;
    if (end - 1 < N) return false;
    int x = 1;
    V left = L::load(s);
#pragma GCC unroll 2  // two vectors per step: SSE4.1 1.2x faster (GCC did not unroll it)
    for (; x + 2 * N - 1 <= width; x += N) {
      const V next = L::load(s + x + N - 1);
      body(x, x, left, L::template shift<1>(left, next), L::template shift<2>(left, next));
      left = next;
    }
    for (; x + N <= end; x += N) body(x, x, L::load(s + x - 1), L::load(s + x), L::load(s + x + 1));
    if (x < end) body(end - N, tail, L::load(s + end - N - 1), L::load(s + end - N), L::load(s + end - N + 1));
    return true;
  }
  // The same vectors for the last output row (no source row).
  template <class Body>
  static bool grid(int width, int tail, Body body) {
    constexpr int N = L::kLanes;
    const int end = width - 1;
    if (end - 1 < N) return false;
    int x = 1;
    for (; x + N <= end; x += N) body(x, x);
    if (x < end) body(end - N, tail);
    return true;
  }

  static void filter_row(const float* s, float* t, int width, int tail) {
    const V norm = L::splat(kNorm);
    t[0] = row_at(s, 0, width);
    if (!row_vectors(s, width, tail, [&](int, int rx, V l, V c, V r) { L::store(t + rx, row_vec(l, c, r, norm)); }))
      for (int x = 1; x < width - 1; ++x) t[x] = row_at(s, x, width);
    if (width > 1) t[width - 1] = row_at(s, width - 1, width);
  }

  // o = column sum of up, mid, down (the last output row).
  static void column(const float* up, const float* mid, const float* down, float* o, int width, int tail) {
    auto one = [&](int x) { o[x] = up[x] + kCentre * mid[x] + down[x]; };
    one(0);
    if (!grid(width, tail, [&](int x, int rx) {
          L::store(o + x, L::add(L::add_twice(L::load(up + rx), L::load(mid + rx)), L::load(down + rx)));
        }))
      for (int x = 1; x < width - 1; ++x) one(x);
    if (width > 1) one(width - 1);
  }

  // next = t of source row s; o = column sum of prev, cur, next (three different rows).
  static void fused(const float* s, const float* prev, const float* cur, float* next, float* o, int width, int tail) {
    const V norm = L::splat(kNorm);
    auto one = [&](int x) {
      const float t = row_at(s, x, width);
      next[x] = t;
      o[x] = prev[x] + kCentre * cur[x] + t;
    };
    one(0);
    if (!row_vectors(s, width, tail, [&](int x, int rx, V l, V c, V r) {
          const V t = row_vec(l, c, r, norm);
          L::store(next + rx, t);
          L::store(o + x, L::add(L::add_twice(L::load(prev + rx), L::load(cur + rx)), t));
        }))
      for (int x = 1; x < width - 1; ++x) one(x);
    if (width > 1) one(width - 1);
  }

  // t[j] in slot j % 3 of scratch (min(height, 3) rows). Where the scratch has room, each
  // slot is placed so that its vector stores (from column 1) are aligned, and has the tail
  // area after the row; else the slots are packed and the tail vector sits in place.
  static void run(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width,
                  int height, float* scratch) {
    constexpr int kA = ScratchAlign::kFloats;
    const int rows = height < 3 ? height : 3;
    const std::ptrdiff_t padded = ScratchAlign::round_up(width) + 2 * kA;  // row, then the tail area
    const bool room = static_cast<std::size_t>(2 * kA + rows * padded) <= conv_tri_scratch_floats(width, height);
    float* base = room ? ScratchAlign::aligned(scratch) + kA - 1 : scratch;
    const std::ptrdiff_t stride = room ? padded : width;
    const int tail = room ? static_cast<int>(ScratchAlign::round_up(width)) + 1 : width - 1 - L::kLanes;
    auto slot = [&](int j) { return base + static_cast<std::ptrdiff_t>(j % 3) * stride; };
    filter_row(src, slot(0), width, tail);
    for (int y = 0; y + 1 < height; ++y)
      fused(src + (y + 1) * src_stride, slot(y > 0 ? y - 1 : 0), slot(y), slot(y + 1), dst + y * dst_stride, width,
            tail);
    const int last = height - 1;
    column(slot(last > 0 ? last - 1 : 0), slot(last), slot(last), dst + last * dst_stride, width, tail);
  }
};

}  // namespace
}  // namespace ubd::conv_tri_vector
