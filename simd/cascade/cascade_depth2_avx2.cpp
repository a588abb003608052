// AVX2 depth-2 soft cascade: the schedule of simd/cascade/cascade_vector.h with the 8-lane binding
// of simd/cascade/cascade_lanes_avx2.h. Same additions per window as the scalar twin.
#include "simd/cascade/cascade_lanes_avx2.h"
#include "simd/cascade/cascade_vector.h"

namespace ubd::avx2 {

int cascade_depth2(const CascadeDepth2Model& model, const CascadeGrid& grid, CascadeHit* hits, int capacity) {
  return cascade_vector::cascade_depth2<CascadeLanes>(model, grid, hits, capacity);
}

}  // namespace ubd::avx2
