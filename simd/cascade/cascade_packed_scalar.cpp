// Scalar reference of the packed soft cascades (complete trees of depth 2, 3 and 4): one window
// at a time, exit at the first stage whose threshold the running score does not exceed. The
// general walk (cascade_general_scalar.cpp) makes the same additions on the same trees; the
// tests hold the two equal.
#include "simd/cascade/cascade_packed_walk.h"
#include "simd/cascade_kernels.h"

namespace ubd::scalar {
namespace {

// The walk is inlined into the scan loop (a call per window cost the scan ~20% on peds30: most
// windows are rejected after a handful of trees).
template <int D>
int scan(const CascadePackedModel<D>& model, const CascadeGrid& grid, CascadeHit* hits, int capacity) {
  int found = 0;
  for (int r = 0; r < grid.rows; ++r) {
    const float* row = grid.origin + r * grid.row_step;
    for (int c = 0; c < grid.cols; ++c) {
      float h;
      if (!cascade_packed::packed_walk(model, 0, row + c * grid.col_step, 0.f, &h)) continue;
      if (found < capacity) hits[found] = CascadeHit{r, c, h};
      ++found;
    }
  }
  return found;
}

}  // namespace

bool cascade_resume(const CascadeDepth2Model& model, int first, const float* window, float h, float* score) {
  return cascade_packed::packed_walk(model, first, window, h, score);
}
bool cascade_resume(const CascadeDepth3Model& model, int first, const float* window, float h, float* score) {
  return cascade_packed::packed_walk(model, first, window, h, score);
}
bool cascade_resume(const CascadeDepth4Model& model, int first, const float* window, float h, float* score) {
  return cascade_packed::packed_walk(model, first, window, h, score);
}

int cascade_depth2(const CascadeDepth2Model& model, const CascadeGrid& grid, CascadeHit* hits, int capacity) {
  return scan(model, grid, hits, capacity);
}
int cascade_depth3(const CascadeDepth3Model& model, const CascadeGrid& grid, CascadeHit* hits, int capacity) {
  return scan(model, grid, hits, capacity);
}
int cascade_depth4(const CascadeDepth4Model& model, const CascadeGrid& grid, CascadeHit* hits, int capacity) {
  return scan(model, grid, hits, capacity);
}

}  // namespace ubd::scalar
