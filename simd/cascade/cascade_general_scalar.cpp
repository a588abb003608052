// Scalar soft cascade for trees of any shape (the toolbox's variable-depth case): walk
// from the root until a leaf. The model view guarantees children point forward inside
// their tree, so every walk ends within nodes_per_tree steps.
#include "simd/cascade_kernels.h"

namespace ubd::scalar {

int cascade_general(const CascadeGeneralModel& m, const CascadeGrid& grid, CascadeHit* hits, int capacity) {
  int found = 0;
  const std::size_t k = static_cast<std::size_t>(m.nodes_per_tree);
  for (int r = 0; r < grid.rows; ++r) {
    for (int c = 0; c < grid.cols; ++c) {
      const float* window = grid.origin + r * grid.row_step + c * grid.col_step;
      float h = 0.f;
      bool passed = true;
      for (int t = 0; t < m.tree_count; ++t) {
        const std::size_t base = static_cast<std::size_t>(t) * k;
        std::size_t node = base;
        while (m.children[node] != 0) {
          const std::size_t left = base + m.children[node];
          node = window[m.offsets[node]] < m.thresholds[node] ? left : left + 1;
        }
        h += m.values[node];
        if (h <= m.stage_thresholds[t]) {
          passed = false;
          break;
        }
      }
      if (!passed) continue;
      if (found < capacity) hits[found] = CascadeHit{r, c, h};
      ++found;
    }
  }
  return found;
}

}  // namespace ubd::scalar
