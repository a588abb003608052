// One window's walk through one packed tree (simd/cascade_kernels.h, CascadeTree): the
// specification's order of comparisons, shared by the scalar scan and the vector kernels'
// scalar parts (first_trees() sampling, a last lane finishing alone).
#pragma once

#include <cstddef>
#include <cstdint>

#include "simd/cascade_kernels.h"

namespace ubd::cascade_packed {
// Internal linkage: the vector ISA files include this too, each compiling its own copy with its
// own flags (a shared inline definition could be linked in its AVX2 build into the scalar path).
namespace {

// The leaf value window reaches in tree `tree`, whose splits read window + offset[n]: from the
// root, go to child 2n + 1 when the feature is below the threshold, else 2n + 2, D times.
template <int D>
inline float packed_leaf(const CascadeTree<D>& tree, const std::uint32_t* offset, const float* window) {
  // The last split level's nodes are kSplits/2 .. kSplits-1; node n there has leaves
  // 2 (n - kSplits/2) and the one after (the form the compiler keeps in registers).
  constexpr int kLastLevel = CascadeTree<D>::kSplits / 2;
  int node = window[offset[0]] < tree.threshold[0] ? 1 : 2;
  for (int level = 1; level < D - 1; ++level) node = 2 * node + (window[offset[node]] < tree.threshold[node] ? 1 : 2);
  const int right = window[offset[node]] < tree.threshold[node] ? 0 : 1;
  return tree.leaf[2 * (node - kLastLevel) + right];
}

// Trees first .. tree_count-1 of one window from running score h; false at the first stage whose
// threshold the score does not exceed. *score is the score after the last tree run.
template <int D>
inline bool packed_walk(const CascadePackedModel<D>& model, int first, const float* window, float h, float* score) {
  for (int t = first; t < model.tree_count; ++t) {
    const CascadeTree<D>& tree = model.trees[t];
    h += packed_leaf<D>(tree, model.offsets + static_cast<std::size_t>(CascadeTree<D>::kSplits) * t, window);
    if (h <= tree.stage_threshold) {
      *score = h;
      return false;
    }
  }
  *score = h;
  return true;
}

}  // namespace
}  // namespace ubd::cascade_packed
