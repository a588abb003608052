// The vertical-difference rule of grad_mag for one output row of a band of rows, shared by
// the scalar kernel (the specification) and the vector schedule (grad_mag_vector.h), so
// that both read the same neighbour rows with the same scale.
//
// A band is `rows` consecutive rows of the planes; row_above / row_below say whether the
// row before its first row / after its last row exist (are valid input). Gy of band row y
// is then (I[y+1] - I[y-1]) / 2 when both neighbours exist, the one-sided I[y+1] - I[y] or
// I[y] - I[y-1] when only one does, and 0 when neither does (a lone row of a one-row plane).
// A whole plane is the band with neither flag: the toolbox's border rule.
#pragma once

#include <cstddef>

namespace ubd::grad_mag_rows {
// Internal linkage: included by files built with different instruction-set flags.
namespace {

struct RowRule {
  std::ptrdiff_t offset;    // of the row's pixel 0 in every plane (elements)
  std::ptrdiff_t up, down;  // offsets from it of the rows read as above / below (0: itself)
  float gy_scale;           // 0.5 central, 1 one-sided, 0 no neighbour
};

inline RowRule row_rule(int y, int rows, bool row_above, bool row_below, std::ptrdiff_t stride) {
  const bool has_up = y > 0 || row_above;
  const bool has_down = y < rows - 1 || row_below;
  RowRule r;
  r.offset = static_cast<std::ptrdiff_t>(y) * stride;
  r.up = has_up ? -stride : 0;
  r.down = has_down ? stride : 0;
  r.gy_scale = has_up && has_down ? 0.5f : (has_up || has_down) ? 1.0f : 0.0f;
  return r;
}

}  // namespace
}  // namespace ubd::grad_mag_rows
