// Block sums written once for every ISA: dst cell = multiplier * sum of its 4 x 4 block
// (shrink = 4, the engine's), kLanes cells at a time with one cell per lane; other shrink
// factors go to scalar. Bound per ISA by aggregate_<isa>.cpp.
//
// Bit-exact with simd/channels/aggregate/aggregate_scalar.cpp: each block row is summed left
// to right (((p0 + p1) + p2) + p3), the block rows top to bottom, then one multiply. A
// horizontal reduction would add in another order; one cell per lane keeps the scalar one.
#pragma once

#include <cstddef>

#include "simd/channels/table/channel_scalar.h"

namespace ubd::aggregate_vector {
// Internal linkage: each ISA's file compiles its own copy with its own instruction set flags.
namespace {

// The policy L: simd/lanes/lanes_<isa>.h (load_cells, cells_in_order, and load_first_cells
// where kMaskedTail).

// multiplier * the 4 x 4 block sums of the cells whose top block row starts at p.
template <class L, bool kAllCells>
typename L::V block_sums(const float* p, std::ptrdiff_t stride, int cells, typename L::V multiplier) {
  using V = typename L::V;
  V acc = L::zero();
  for (int r = 0; r < 4; ++r) {
    V px[4];
    if constexpr (kAllCells) {
      L::load_cells(p + r * stride, px);
    } else {
      L::load_first_cells(p + r * stride, cells, px);
    }
    const V row_sum = L::add(L::add(L::add(px[0], px[1]), px[2]), px[3]);
    acc = r == 0 ? row_sum : L::add(acc, row_sum);
  }
  return L::cells_in_order(L::mul(acc, multiplier));
}

// The scalar order for one cell (the row tail of ISAs without masked tails).
inline float block_sum_scalar(const float* p, std::ptrdiff_t stride, float multiplier) {
  float sum = 0;
  for (int r = 0; r < 4; ++r) {
    const float* b = p + r * stride;
    const float row_sum = b[0] + b[1] + b[2] + b[3];
    sum = r == 0 ? row_sum : sum + row_sum;
  }
  return sum * multiplier;
}

template <class L>
void aggregate(const float* src, std::ptrdiff_t src_stride, int cells_w, int cells_h, int shrink, float multiplier,
               float* dst, std::ptrdiff_t dst_stride) {
  if (shrink != 4) {
    scalar::aggregate(src, src_stride, cells_w, cells_h, shrink, multiplier, dst, dst_stride);
    return;
  }
  const typename L::V mult = L::splat(multiplier);
  for (int cy = 0; cy < cells_h; ++cy) {
    float* out = dst + cy * dst_stride;
    const float* block_rows = src + static_cast<std::ptrdiff_t>(cy) * 4 * src_stride;
    int cx = 0;
    for (; cx + L::kLanes <= cells_w; cx += L::kLanes)
      L::store(out + cx, block_sums<L, true>(block_rows + cx * 4, src_stride, L::kLanes, mult));
    if constexpr (L::kMaskedTail) {
      if (cx < cells_w) {
        const int cells = cells_w - cx;
        L::store_first(out + cx, block_sums<L, false>(block_rows + cx * 4, src_stride, cells, mult), cells);
      }
    } else {
      for (; cx < cells_w; ++cx) out[cx] = block_sum_scalar(block_rows + cx * 4, src_stride, multiplier);
    }
  }
}

// data *= factor, element-wise (the pyramid's power-law correction).
template <class L>
void multiply(float* data, std::ptrdiff_t stride, int width, int height, float factor) {
  const typename L::V f = L::splat(factor);
  for (int y = 0; y < height; ++y) {
    float* row = data + y * stride;
    int x = 0;
    for (; x + L::kLanes <= width; x += L::kLanes) L::store(row + x, L::mul(L::load(row + x), f));
    if constexpr (L::kMaskedTail) {
      if (x < width) L::store_first(row + x, L::mul(L::load_first(row + x, width - x), f), width - x);
    } else {
      for (; x < width; ++x) row[x] *= factor;
    }
  }
}

}  // namespace
}  // namespace ubd::aggregate_vector
