// Rotation-invariant uniform LBP written once for every ISA: kLanes interior pixels of a row
// at a time, the border columns and short rows through the scalar span. Bound per ISA by
// lbp_<isa>.cpp.
//
// Bit-exact with simd/channels/lbp/lbp_scalar.cpp: the comparisons are the scalar's
// (neighbour >= centre, false for NaN) and the result is a lookup in the scalar kernel's own
// pattern -> code/9 table (simd/channels/lbp/lbp_patterns.h).
#pragma once

#include <cstddef>

#include "simd/channels/lbp/lbp_patterns.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::lbp_vector {
// Internal linkage: each ISA's file compiles its own copy with its own instruction set flags.
namespace {

// The policies: L, simd/lanes/lanes_<isa>.h; Table, the 256 pattern values:
//   explicit Table(const float* values);  V lookup(I pattern) const;  // pattern in [0, 256)

// The lanes' own table lookup (a gather or scalar loads).
template <class L>
struct LookupTable {
  const float* values;
  explicit LookupTable(const float* v) : values(v) {}
  typename L::V lookup(typename L::I pattern) const { return L::lookup(values, pattern); }
};

// Pattern of the kLanes pixels at x: bit p set where neighbour p >= the centre (the neighbour
// order of the scalar kernel).
template <class L>
typename L::I patterns(const float* up, const float* mid, const float* down, int x) {
  const typename L::V c = L::load(mid + x);
  const float* neighbour[8] = {mid + x + 1, up + x + 1,   up + x,   up + x - 1,
                               mid + x - 1, down + x - 1, down + x, down + x + 1};
  typename L::I pattern = L::splat_int(0);
  for (int p = 0; p < 8; ++p) pattern = L::or_where_greater_equal(pattern, L::load(neighbour[p]), c, 1 << p);
  return pattern;
}

template <class L, class Table>
void lbp(const float* gray, std::ptrdiff_t src_stride, int width, int height, float* dst, std::ptrdiff_t dst_stride) {
  const Table table(lbp_pattern_values());
  for (int y = 0; y < height; ++y) {
    const float* mid = gray + y * src_stride;
    const float* up = y > 0 ? mid - src_stride : mid;
    const float* down = y < height - 1 ? mid + src_stride : mid;
    float* out = dst + y * dst_stride;
    int x = 0;
    if (width >= L::kLanes + 2) {
      scalar::lbp_span(gray, src_stride, width, height, y, 0, 1, out);
      // Interior pixels [1, width - 1) in vectors; the last vector is moved back to end at
      // width - 1 (recomputing some pixels, identically): only the border is scalar.
      const int last = width - 1 - L::kLanes;
      for (x = 1; x <= last + L::kLanes - 1; x += L::kLanes) {
        if (x > last) x = last;
        L::store(out + x, table.lookup(patterns<L>(up, mid, down, x)));
      }
      x = width - 1;
    }
    scalar::lbp_span(gray, src_stride, width, height, y, x, width, out);
  }
}

}  // namespace
}  // namespace ubd::lbp_vector
