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
// Complete trees of depth 2, 3 and 4 have packed scans on every ISA (depth 2, the toolbox's and
// the paper's, and the trainer's deeper members); trees of any other shape take the general
// walk, which is scalar in every table and the reference for all of them.
#pragma once

#include <cstddef>
#include <cstdint>

#include "simd/isa.h"

namespace ubd {

// One complete tree of depth D, packed for the fast paths: the 2^D - 1 split thresholds in heap
// order (node n's children are 2n + 1 and 2n + 2; go left when feature < threshold), the 2^D
// leaves left to right, then the stage threshold: 2^(D+1) floats, so a tree is 32, 64 or 128
// bytes and never straddles more cache lines than it must. The split order is the blob's own
// (the trainer writes the splits in level order), so the engine packs a tree by copying.
template <int D>
struct CascadeTree {
  static constexpr int kDepth = D;
  static constexpr int kSplits = (1 << D) - 1;
  float threshold[kSplits];
  float leaf[1 << D];
  float stage_threshold;
};
using CascadeDepth2Tree = CascadeTree<2>;
using CascadeDepth3Tree = CascadeTree<3>;
using CascadeDepth4Tree = CascadeTree<4>;
static_assert(sizeof(CascadeDepth2Tree) == 32 && sizeof(CascadeDepth3Tree) == 64 && sizeof(CascadeDepth4Tree) == 128,
              "packed tree layout");

// A packed cascade at one level: tree t's split n reads the feature at window +
// offsets[kSplits*t + n].
template <int D>
struct CascadePackedModel {
  using Tree = CascadeTree<D>;
  static constexpr int kDepth = D;
  static constexpr int kSplits = Tree::kSplits;
  const Tree* trees = nullptr;             // [tree_count]
  const std::uint32_t* offsets = nullptr;  // [kSplits * tree_count]
  int tree_count = 0;
};
using CascadeDepth2Model = CascadePackedModel<2>;
using CascadeDepth3Model = CascadePackedModel<3>;
using CascadeDepth4Model = CascadePackedModel<4>;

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
template <int D>
using CascadePackedFn = int (*)(const CascadePackedModel<D>& model, const CascadeGrid& grid, CascadeHit* hits,
                                int capacity);
using CascadeDepth2Fn = CascadePackedFn<2>;
using CascadeGeneralFn = int (*)(const CascadeGeneralModel& model, const CascadeGrid& grid, CascadeHit* hits,
                                 int capacity);

struct CascadeKernels {
  CascadeDepth2Fn depth2;
  CascadePackedFn<3> depth3;
  CascadePackedFn<4> depth4;
  CascadeGeneralFn general;
};

const CascadeKernels& cascade_kernels();             // table of active_isa()
const CascadeKernels& cascade_kernels_for(Isa isa);  // a given ISA (scalar when not compiled in)

namespace scalar {
int cascade_depth2(const CascadeDepth2Model& model, const CascadeGrid& grid, CascadeHit* hits, int capacity);
int cascade_depth3(const CascadeDepth3Model& model, const CascadeGrid& grid, CascadeHit* hits, int capacity);
int cascade_depth4(const CascadeDepth4Model& model, const CascadeGrid& grid, CascadeHit* hits, int capacity);
int cascade_general(const CascadeGeneralModel& model, const CascadeGrid& grid, CascadeHit* hits, int capacity);
// One window from tree `first` on with running score `h`; true when it passes every tree, its
// score in *score. The vector versions hand a window over to it (columns at the right edge of
// a narrow row, a last surviving lane, so one long-lived window does not keep a vector busy).
bool cascade_resume(const CascadeDepth2Model& model, int first, const float* window, float h, float* score);
bool cascade_resume(const CascadeDepth3Model& model, int first, const float* window, float h, float* score);
bool cascade_resume(const CascadeDepth4Model& model, int first, const float* window, float h, float* score);
}  // namespace scalar
// The vector scans of packed cascades, with the specification's signature.
namespace sse41 {
decltype(scalar::cascade_depth2) cascade_depth2;
decltype(scalar::cascade_depth3) cascade_depth3;
decltype(scalar::cascade_depth4) cascade_depth4;
}  // namespace sse41
namespace avx2 {
decltype(scalar::cascade_depth2) cascade_depth2;
decltype(scalar::cascade_depth3) cascade_depth3;
decltype(scalar::cascade_depth4) cascade_depth4;
}  // namespace avx2
namespace avx512 {
decltype(scalar::cascade_depth2) cascade_depth2;
decltype(scalar::cascade_depth3) cascade_depth3;
decltype(scalar::cascade_depth4) cascade_depth4;
}  // namespace avx512
namespace neon {
decltype(scalar::cascade_depth2) cascade_depth2;
decltype(scalar::cascade_depth3) cascade_depth3;
decltype(scalar::cascade_depth4) cascade_depth4;
}  // namespace neon

}  // namespace ubd
