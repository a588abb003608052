// The triangle filter for the vector ISAs: one schedule, instantiated by the SSE4.1, AVX2,
// AVX-512 and NEON conv_tri.cpp files with their lane type. Include it after the ISA's
// fp_contract_off.h (no FMA contraction), and only from those files.
//
// Bit-exact with simd/channels/smoothing/conv_tri_scalar.cpp (the specification): every output element gets
// the same operations on the same values in the same order; only the schedule differs.
// Row tails are handled by one last vector moved back over the end of the row (it
// recomputes some outputs with the same values), so no loop has a per-element border test.
//
// Radius 1: one pass over the plane. The row-filtered rows t live in three rows of scratch
// (t[j] in row j % 3); the loop that row-filters source row y + 1 also emits output row y
// from t[y-1], t[y] and the freshly filtered vector. Its three taps come from one load per
// vector and two lane shifts of it and the previous one (unaligned loads that straddle
// cache lines are what limited it). The first and last columns (reflected taps) are
// scalar, once per row.
//
// Radius r >= 2 (n = r + 1): the pair sums of the specification are shared between
// neighbouring outputs. Along a row, P[k] = e[k] + e[k+1] (e: the row with r reflected
// samples each side, never materialised), box[k] = P[k] + P[k+2] + ... (+ e[k+r] for odd
// n), Q[k] = box[k] + box[k+1] and X[i] = Q[i] + Q[i+2] + ... (+ box[i+r]) are whole-row
// passes over two short buffers, or, where a lane shift is one instruction (kCheapShifts)
// and the radius small enough, one pass in registers (RowInRegisters); down the columns the same four sums are taken
// over rows kept in rings (row-filtered rows X, P, box and Q rows), fused in one pass per output row,
// which is emitted as soon as its last input row is in. Plane row j is row-filtered once,
// when first needed; at the borders the reflected rows are served from the X ring (it keeps
// the last min(height, r) filtered rows: the rows a border reflects onto are among them).
// In place (dst == src) is safe: output row y is written after source rows up to y + r
// have been read, and no source row is read twice.
//
// Scratch: radius 1 takes min(height, 3) rows (each rounded up to 16 floats, plus the tail
// area, and aligned when there is room); radius >= 2 takes 2 row buffers of width + 2r + 80
// and min(height, r) + 2r + 2 ring rows, each rounded up to 16 floats and 64-byte aligned.
// When that exceeds conv_tri_scratch_floats() (planes lower than about 2r + 4 rows), or for
// an aliasing the schedule does not handle (dst == src with a different stride), the
// scalar kernel runs instead.
//
// Files: conv_tri_lanes.h (lane policy, shared helpers), conv_tri_radius1.h,
// conv_tri_boxes.h (radius >= 2); this one picks the path.
#pragma once

#include <cstddef>

#include "simd/channel_kernels.h"
#include "simd/channels/smoothing/conv_tri_boxes.h"
#include "simd/channels/smoothing/conv_tri_radius1.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::conv_tri_vector {
namespace {  // internal linkage, see conv_tri_lanes.h

template <class L>
void conv_tri(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width, int height,
              int radius, float* scratch) {
  if (width <= 0 || height <= 0) return;  // nothing to filter (the vector schedules assume a row)
  const bool odd_alias = src == dst && src_stride != dst_stride;
  if (radius <= 0 || odd_alias) {
    scalar::conv_tri(src, src_stride, dst, dst_stride, width, height, radius, scratch);
    return;
  }
  if (radius == 1) {
    Radius1<L>::run(src, src_stride, dst, dst_stride, width, height, scratch);
    return;
  }
  const TreeLayout layout = TreeLayout::of(width, height, radius);
  if (layout.floats > conv_tri_scratch_floats(width, height) || radius / 2 + 1 > Tree<L>::kMaxTerms) {
    scalar::conv_tri(src, src_stride, dst, dst_stride, width, height, radius, scratch);
    return;
  }
  Tree<L>::run(src, src_stride, dst, dst_stride, width, height, radius, scratch, layout);
}

}  // namespace
}  // namespace ubd::conv_tri_vector
