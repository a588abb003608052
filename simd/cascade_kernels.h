// Soft-cascade evaluation kernels: score every window of one pyramid level with a boosted
// tree ensemble, rejecting a window as soon as its running score drops to the stage
// threshold (DESIGN.md section 4).
//
// Window (r, c) has its top-left cell at origin + r*row_step + c*col_step; a node's feature
// is the float at that window pointer + the node's offset (channel*channel_stride +
// row*row_stride + col, precomputed per level by the caller and kept apart from the
// level-independent tree so that a caller can keep one offset table per level). A window survives when it
// passes every tree; its score is the sum of its leaf values. Survivors are written in
// row-major order (r outer, c inner) by every ISA.
//
// The vector versions work breadth-first on batches of windows, one window per lane: adjacent
// windows for the first trees, then the survivors compacted into full vectors (schedule in
// simd/cascade/cascade_batch.h and simd/cascade/cascade_vector.h); they perform the same float additions in
// the same order per window as the scalar reference, so results are bit-exact (asserted in
// tests/unit/cascade_kernels_test.cpp and, on real pyramids, tests/unit/detector_golden_test.cpp).
// The general-depth path is scalar in every table: variable-depth models are rare and it is the
// reference for them.
#pragma once

#include <cstddef>
#include <cstdint>

#include "simd/isa.h"

namespace ubd {

// One complete depth-2 tree, packed into 32 bytes (half a cache line) for the fast path: nodes
// 0 (root), 1 (left), 2 (right); leaves 3, 4 (under node 1) and 5, 6 (under node 2). Go left
// when feature < threshold.
struct CascadeDepth2Tree {
  float threshold[3];
  float leaf[4];
  float stage_threshold;
};
static_assert(sizeof(CascadeDepth2Tree) == 32, "packed tree layout");

// A depth-2 cascade at one level: tree t's node n reads the feature at window + offsets[3*t + n].
struct CascadeDepth2Model {
  const CascadeDepth2Tree* trees = nullptr;  // [tree_count]
  const std::uint32_t* offsets = nullptr;    // [3 * tree_count]
  int tree_count = 0;
};

// Trees of any shape: flat node arrays, tree t owns nodes [t*K, (t+1)*K); children[n] is the
// tree-local index of the left child (right = left + 1), 0 for a leaf.
struct CascadeGeneralModel {
  const std::uint32_t* offsets = nullptr;
  const float* thresholds = nullptr;
  const std::uint32_t* children = nullptr;
  const float* values = nullptr;
  const float* stage_thresholds = nullptr;  // [T]
  int tree_count = 0;
  int nodes_per_tree = 0;
};

struct CascadeGrid {
  const float* origin = nullptr;
  int rows = 0;
  int cols = 0;
  std::ptrdiff_t row_step = 0;  // floats between vertically adjacent windows
  std::ptrdiff_t col_step = 0;  // floats between horizontally adjacent windows
};

struct CascadeHit {
  std::int32_t row;
  std::int32_t col;
  float score;
};

// Both return the number of surviving windows; at most `capacity` are written (a caller
// that passes rows*cols never loses one).
using CascadeDepth2Fn = int (*)(const CascadeDepth2Model& model, const CascadeGrid& grid, CascadeHit* hits,
                                int capacity);
using CascadeGeneralFn = int (*)(const CascadeGeneralModel& model, const CascadeGrid& grid, CascadeHit* hits,
                                 int capacity);

struct CascadeKernels {
  CascadeDepth2Fn depth2;
  CascadeGeneralFn general;
};

const CascadeKernels& cascade_kernels();             // table of active_isa()
const CascadeKernels& cascade_kernels_for(Isa isa);  // a given ISA (scalar when not compiled in)

namespace scalar {
int cascade_depth2(const CascadeDepth2Model& model, const CascadeGrid& grid, CascadeHit* hits, int capacity);
int cascade_general(const CascadeGeneralModel& model, const CascadeGrid& grid, CascadeHit* hits, int capacity);
// Score of one window (depth-2 trees); true when it passes every tree. Used by the vector
// versions for the columns left over at the right edge of a row.
bool cascade_depth2_window(const CascadeDepth2Model& model, const float* window, float* score);
// The same, continuing from tree `first` with running score `h` (a vector version hands its
// last surviving lane over, so one long-lived window does not keep a whole vector busy).
bool cascade_depth2_resume(const CascadeDepth2Model& model, int first, const float* window, float h, float* score);
}  // namespace scalar
// The vector scans of depth-2 cascades, with the specification's signature.
namespace sse41 {
decltype(scalar::cascade_depth2) cascade_depth2;
}
namespace avx2 {
decltype(scalar::cascade_depth2) cascade_depth2;
}
namespace avx512 {
decltype(scalar::cascade_depth2) cascade_depth2;
}
namespace neon {
decltype(scalar::cascade_depth2) cascade_depth2;
}

}  // namespace ubd
