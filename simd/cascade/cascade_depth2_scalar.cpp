// Scalar reference of the depth-2 soft cascade: one window at a time, exit at the first
// stage whose threshold the running score does not exceed.
#include "simd/cascade_kernels.h"

namespace ubd::scalar {
namespace {

// The one definition of a window's walk; inlined into the scan loop (a call per window cost
// the scan ~20% on peds30: most windows are rejected after a handful of trees).
inline bool walk(const CascadeDepth2Model& model, int first, const float* window, float h, float* score) {
  for (int t = first; t < model.tree_count; ++t) {
    const CascadeDepth2Tree& tree = model.trees[t];
    const std::uint32_t* offset = model.offsets + 3 * static_cast<std::size_t>(t);
    const int node = window[offset[0]] < tree.threshold[0] ? 1 : 2;
    const int leaf = (node - 1) * 2 + (window[offset[node]] < tree.threshold[node] ? 0 : 1);
    h += tree.leaf[leaf];
    if (h <= tree.stage_threshold) {
      *score = h;
      return false;
    }
  }
  *score = h;
  return true;
}

}  // namespace

bool cascade_depth2_window(const CascadeDepth2Model& model, const float* window, float* score) {
  return walk(model, 0, window, 0.f, score);
}

bool cascade_depth2_resume(const CascadeDepth2Model& model, int first, const float* window, float h, float* score) {
  return walk(model, first, window, h, score);
}

int cascade_depth2(const CascadeDepth2Model& model, const CascadeGrid& grid, CascadeHit* hits, int capacity) {
  int found = 0;
  for (int r = 0; r < grid.rows; ++r) {
    const float* row = grid.origin + r * grid.row_step;
    for (int c = 0; c < grid.cols; ++c) {
      float h;
      if (!walk(model, 0, row + c * grid.col_step, 0.f, &h)) continue;
      if (found < capacity) hits[found] = CascadeHit{r, c, h};
      ++found;
    }
  }
  return found;
}

}  // namespace ubd::scalar
