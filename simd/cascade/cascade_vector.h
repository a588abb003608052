// The packed soft cascades (complete trees of depth D = 2, 3, 4) for the vector ISAs: the
// breadth-first batch schedule of simd/cascade/cascade_batch.h written once over the tree depth
// and the lane binding, instantiated by the SSE4.1, AVX2, AVX-512 and NEON cascade_packed_<isa>.cpp
// files. Include it only from those files.
//
// Every window gets the additions of simd/cascade/cascade_packed_scalar.cpp (the specification) in
// the same order and stops at the same tree, so scores are bit-exact; survivors come out in
// row-major order. A tree's leaf is found without branches: each of its 2^D - 1 splits is
// compared in every lane and the leaves are selected bottom-up (the same code for every D;
// depth 2 keeps its child-only loads for listed windows, below).
//
// The lane binding L provides (V: float vector, M: lane mask, I: kLanes int32 window offsets
// or indices, opaque to the schedule, which only makes them and hands them back):
//   static constexpr int kLanes;
//   using Last = ...;                   // the binding of the last-tree stage: L itself, or a
//                                       // narrower one (adjacent windows of a few clustered
//                                       // survivors: a wide vector runs mostly dead lanes)
//   static constexpr int kListRarity;   // first_trees() hand-over fraction, see cascade_batch.h
//   static constexpr bool kGatherChild; // listed windows of depth-2 trees load the root, then
//                                       // only the child they go to (worth it where a gather
//                                       // costs as much as kLanes loads); needs add_unless
//   static V zero();  static V splat(float);  static V add(V, V);
//   static V load(const float*);  static void store(float*, V);  (unaligned)
//   static M less(V a, V b);   // a < b, false with a NaN
//   static M above(V a, V b);  // !(a <= b), true with a NaN
//   static V select(M m, V if_set, V if_clear);
//   static M both(M, M);  static M all();
//   static M first_lanes(int n);        // lanes j < n (n may exceed kLanes)
//   static int bits(M);  static M from_bits(int);  // bit j = lane j
//   static I iota(int start);           // start + j
//   static I strided(int start, int step, int used);  // start + j*step for j < used, else start
//   static I load_offsets(const std::int32_t*);       // kLanes entries, unaligned
//   static V gather(const float* base, I offsets);    // base[offsets[j]]
//   static I add_unless(I offsets, M m, int delta);   // offsets[j] + (m[j] ? 0 : delta)
//   // Stores the lanes of (offset, score, index) set in `live` at list position `at`, in lane
//   // order, and returns the position after them. It may write up to kLanes entries (the list
//   // has that much slack), but every offset it leaves in the list, past the end too, must be
//   // one of `offset`'s lanes or one already there: the list then only ever holds windows of
//   // the grid, so a part-full vector of listed windows reads nothing outside it.
//   static int append_live(SurvivorList<kLanes>& list, int at, M live, I offset, V score, I index);
#pragma once

#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <utility>

#include "simd/cascade/cascade_batch.h"
#include "simd/cascade_kernels.h"

namespace ubd::cascade_vector {
// Internal linkage: each ISA's file compiles its own copy with its own instruction set flags.
namespace {

template <class L>
using List = cascade_batch::SurvivorList<L::kLanes>;

// Split n of tree t is read at window + offsets[kSplits*t + n].
template <int D>
inline const std::uint32_t* node_offsets(const CascadePackedModel<D>& model, int t) {
  return model.offsets + static_cast<std::size_t>(CascadeTree<D>::kSplits) * t;
}

// The value of the leaf each lane reaches below node N, given `feature(n)`, the lanes' features
// at split n: both subtrees' values, then the lanes' choice between them (bottom-up selects).
template <class L, int D, int N, class Feature>
inline typename L::V subtree_value(const CascadeTree<D>& tree, const Feature& feature) {
  constexpr int kSplits = CascadeTree<D>::kSplits;
  if constexpr (N >= kSplits) {
    return L::splat(tree.leaf[N - kSplits]);
  } else {
    const auto left = L::less(feature(std::integral_constant<int, N>()), L::splat(tree.threshold[N]));
    return L::select(left, subtree_value<L, D, 2 * N + 1>(tree, feature),
                     subtree_value<L, D, 2 * N + 2>(tree, feature));
  }
}

// The leaf each lane reaches, its features at split n read from std::get<n>(node) + x (contiguous
// windows; `node` a tuple of the splits' feature pointers, see split_pointers()).
template <class L, int D, class Pointers>
inline typename L::V loaded_leaf(const CascadeTree<D>& tree, const Pointers& node, std::ptrdiff_t x) {
  return subtree_value<L, D, 0>(tree, [&](auto n) { return L::load(std::get<n>(node) + x); });
}

// The same, features gathered at node[n] + offsets.
template <class L, int D>
inline typename L::V gathered_leaf(const CascadeTree<D>& tree, const float* const* node, typename L::I offsets) {
  return subtree_value<L, D, 0>(tree, [&](auto n) { return L::gather(node[n], offsets); });
}

// Lanes that pass the stage: !(h <= stage threshold), the scalar loop's test, NaN-exact.
template <class L, int D>
inline typename L::M passes(const CascadeTree<D>& tree, typename L::V h) {
  return L::above(h, L::splat(tree.stage_threshold));
}

// The feature pointers of tree t's splits for the window at `base`, as a tuple of scalars
// (which a loop keeps in registers).
template <int D, std::size_t... N>
inline auto split_pointers(const CascadePackedModel<D>& model, int t, const float* base, std::index_sequence<N...>) {
  const std::uint32_t* offset = node_offsets(model, t);
  return std::make_tuple((base + offset[N])...);
}
template <int D>
inline auto split_pointers(const CascadePackedModel<D>& model, int t, const float* base) {
  return split_pointers(model, t, base, std::make_index_sequence<CascadeTree<D>::kSplits>());
}

// Pointers to the feature of every split of tree t for the window at `base`.
template <int D>
struct NodePointers {
  const float* at[CascadeTree<D>::kSplits];
  NodePointers(const CascadePackedModel<D>& model, int t, const float* base) {
    const std::uint32_t* offset = node_offsets(model, t);
    for (int n = 0; n < CascadeTree<D>::kSplits; ++n) at[n] = base + offset[n];
  }
};

// The first `first` trees of kLanes windows at grid offsets `offsets` (lanes outside `valid`
// are dropped; their offsets must still be windows of the grid), survivors appended to the list.
template <class L, int D>
inline void gathered_first_trees(const CascadePackedModel<D>& model, int first, const float* origin,
                                 typename L::I offsets, typename L::M valid, typename L::I index, List<L>& list) {
  auto h = L::zero();
  auto alive = valid;
  for (int t = 0; t < first; ++t) {
    const CascadeTree<D>& tree = model.trees[t];
    const NodePointers<D> node(model, t, origin);
    h = L::add(h, gathered_leaf<L, D>(tree, node.at, offsets));
    alive = L::both(alive, passes<L, D>(tree, h));
  }
  list.count = L::append_live(list, list.count, alive, offsets, h, index);
}

// One tree over kLanes adjacent windows at x: running scores hx, live lanes alive_x.
template <class L, int D, class Pointers>
inline void advance_block(const CascadeTree<D>& tree, const Pointers& node, std::ptrdiff_t x, typename L::V& hx,
                          typename L::M& alive_x) {
  hx = L::add(hx, loaded_leaf<L, D>(tree, node, x));
  alive_x = L::both(alive_x, passes<L, D>(tree, hx));
}

// Trees 0 .. first-1 over the adjacent windows of a row segment starting at `row`: `blocks`
// whole vectors from the segment start, then, when `overlap`, the vector ending at the segment
// end (x = last). Tree by tree over the whole segment, so that each split's features stream
// through one row of one channel (a handful of prefetch streams instead of 2^D - 1 per tree).
// The loops get a function of their own and local copies of each tree and its pointers: vector
// stores may alias anything, so values read through a pointer are reloaded after each, and
// inlined in the scan the pointers did not stay in registers.
template <class L, int D>
__attribute__((noinline)) void contiguous_first_trees(const CascadePackedModel<D>& model, int first, const float* row,
                                                      int blocks, bool overlap, int last, typename L::V* h,
                                                      typename L::M* alive) {
  for (int t = 0; t < first; ++t) {
    const CascadeTree<D> tree = model.trees[t];
    const auto node = split_pointers(model, t, row);
    for (int b = 0; b < blocks; ++b) advance_block<L, D>(tree, node, b * L::kLanes, h[b], alive[b]);
    if (overlap) advance_block<L, D>(tree, node, last, h[blocks], alive[blocks]);
  }
}

// First trees of windows (r, c0 .. c0+len-1): whole vectors of adjacent windows, then the
// rest of the segment in one more vector: with contiguous windows, the vector of the row's
// kLanes windows that ends at the segment end, the lanes already covered masked off (plain
// loads instead of a gather); else, or in rows narrower than a vector, a gathered vector
// whose missing lanes repeat window c.
template <class L, bool kContiguous, int D>
void first_segment(const CascadePackedModel<D>& model, int first, const CascadeGrid& grid, int r, int c0, int len,
                   List<L>& list) {
  constexpr int n = L::kLanes;
  const int step = static_cast<int>(grid.col_step);
  const int row_offset = static_cast<int>(r * grid.row_step);
  const int row_index = r * grid.cols;
  int c = c0;
  if (kContiguous) {
    const int blocks = len / n;
    const int left = len - blocks * n;
    const bool overlap = left > 0 && grid.cols >= n;  // c0 + len - n is then a window of the row
    const int vectors = blocks + (overlap ? 1 : 0);
    typename L::V h[cascade_batch::kCapacity / n];
    typename L::M alive[cascade_batch::kCapacity / n];
    for (int b = 0; b < blocks; ++b) {
      h[b] = L::zero();
      alive[b] = L::all();
    }
    if (overlap) {
      h[blocks] = L::zero();
      alive[blocks] = L::from_bits(((1 << n) - 1) & ~((1 << (n - left)) - 1));
    }
    contiguous_first_trees<L, D>(model, first, grid.origin + row_offset + c0, blocks, overlap, len - n, h, alive);
    for (int b = 0; b < vectors; ++b) {
      const int x = b < blocks ? b * n : len - n;
      list.count = L::append_live(list, list.count, alive[b], L::iota(row_offset + c0 + x), h[b],
                                  L::iota(row_index + c0 + x));
    }
    if (overlap || left == 0) return;
    c += blocks * n;
  } else {
    for (; c + n <= c0 + len; c += n)
      gathered_first_trees<L, D>(model, first, grid.origin, L::strided(row_offset + c * step, step, n), L::all(),
                                 L::iota(row_index + c), list);
  }
  if (c == c0 + len) return;
  const int left = c0 + len - c;
  gathered_first_trees<L, D>(model, first, grid.origin, L::strided(row_offset + c * step, step, left),
                             L::first_lanes(left), L::iota(row_index + c), list);
}

// The leaf of a depth-2 tree for listed lanes, loading the root's feature and then only that
// of the child the lane goes to: base + offsets + right_minus_left where the root goes right.
// Deeper trees gather every split: a lane's node at level k is one of 2^k, whose offsets no
// single difference relates.
template <class L>
inline typename L::V child_gathered_leaf(const CascadeDepth2Tree& tree, const float* root, const float* left_child,
                                         int right_minus_left, typename L::I offsets) {
  const auto left0 = L::less(L::gather(root, offsets), L::splat(tree.threshold[0]));
  const auto child = L::add_unless(offsets, left0, right_minus_left);
  const auto child_threshold = L::select(left0, L::splat(tree.threshold[1]), L::splat(tree.threshold[2]));
  const auto left_side = L::less(L::gather(left_child, child), child_threshold);
  const auto under1 = L::select(left_side, L::splat(tree.leaf[0]), L::splat(tree.leaf[1]));
  const auto under2 = L::select(left_side, L::splat(tree.leaf[2]), L::splat(tree.leaf[3]));
  return L::select(left0, under1, under2);
}

// The difference of the offsets of a depth-2 tree's right and left children when adding it in
// int32 lanes keeps them int32 (child-only loads), else no value (every split gathered).
template <int D>
inline bool child_delta(const std::uint32_t* offset, int* delta) {
  if constexpr (D != 2) {
    return false;
  } else {
    const long long d = static_cast<long long>(offset[2]) - static_cast<long long>(offset[1]);
    *delta = static_cast<int>(d);
    return d >= -cascade_batch::kMaxLaneOffset && d <= cascade_batch::kMaxLaneOffset;
  }
}

// The leaf of one tree for listed windows at grid offsets `offsets`.
template <class L, int D>
inline typename L::V listed_leaf(const CascadeTree<D>& tree, const float* const* node, bool child_gather,
                                 int right_minus_left, typename L::I offsets) {
  if constexpr (L::kGatherChild && D == 2) {
    if (child_gather) return child_gathered_leaf<L>(tree, node[0], node[1], right_minus_left, offsets);
  }
  return gathered_leaf<L, D>(tree, node, offsets);
}

// Trees first .. last-1 over the list, one tree at a time, compacting in place (the write
// position never passes the read position, and entries past the end are windows too, see
// append_live).
template <class L, int D>
void list_trees(const CascadePackedModel<D>& model, int first, int last, const float* origin, List<L>& list) {
  constexpr int n = L::kLanes;
  for (int t = first; t < last && list.count > 0; ++t) {
    const CascadeTree<D>& tree = model.trees[t];
    const NodePointers<D> node(model, t, origin);
    int delta = 0;
    const bool child_gather = child_delta<D>(node_offsets(model, t), &delta);
    int kept = 0;
    for (int i = 0; i < list.count; i += n) {
      const auto valid = L::first_lanes(list.count - i);
      const auto offsets = L::listed_offsets(list.offset + i, valid);
      const auto h = L::add(L::load(list.score + i), listed_leaf<L, D>(tree, node.at, child_gather, delta, offsets));
      kept = L::append_live(list, kept, L::both(valid, passes<L, D>(tree, h)), offsets, h,
                            L::load_offsets(list.index + i));
    }
    list.count = kept;
  }
}

// Trees first .. tree_count-1 of kLanes adjacent windows (lane j = window + j*col_step) whose
// live lanes `mask` have running scores `scores`; returns the survivors' mask, their scores
// in `scores`. Dead lanes keep their score. A single live lane finishes on the scalar path,
// so one long-lived window does not keep the whole vector busy.
template <class L, bool kContiguous, int D>
int last_trees(const CascadePackedModel<D>& model, int first, const float* window, std::ptrdiff_t col_step, int mask,
               float* scores) {
  const auto lane_offsets = L::strided(0, static_cast<int>(col_step), L::kLanes);
  auto alive = L::from_bits(mask);
  auto h = L::load(scores);
  for (int t = first; t < model.tree_count; ++t) {
    if ((mask & (mask - 1)) == 0) {
      L::store(scores, h);
      const int lane = __builtin_ctz(static_cast<unsigned>(mask));
      const bool passed = scalar::cascade_resume(model, t, window + lane * col_step, scores[lane], &scores[lane]);
      return passed ? mask : 0;
    }
    const CascadeTree<D>& tree = model.trees[t];
    const auto next = L::add(h, kContiguous
                                    ? loaded_leaf<L, D>(tree, split_pointers(model, t, window), 0)
                                    : gathered_leaf<L, D>(tree, NodePointers<D>(model, t, window).at, lane_offsets));
    h = L::select(alive, next, h);
    alive = L::both(alive, passes<L, D>(tree, next));
    mask = L::bits(alive);
    if (mask == 0) return 0;
  }
  L::store(scores, h);
  return mask;
}

template <class L, bool kContiguous, int D>
int scan(const CascadePackedModel<D>& model, const CascadeGrid& grid, CascadeHit* hits, int capacity) {
  using Last = typename L::Last;
  constexpr int n = Last::kLanes;
  const int listed = model.tree_count < cascade_batch::kListTrees ? model.tree_count : cascade_batch::kListTrees;
  const int first = cascade_batch::first_trees(model, grid, listed, L::kListRarity);
  List<L> list;
  auto finish = [&](List<L>& l, int found) {
    list_trees<L, D>(model, first, listed, grid.origin, l);
    cascade_batch::for_each_run<n>(l, grid.cols, [&](int r, int start, int mask, float* scores) {
      const float* window = grid.origin + r * grid.row_step + start * grid.col_step;
      if (grid.cols < n) {
        mask = scalar::cascade_resume(model, listed, window, scores[0], &scores[0]) ? 1 : 0;
      } else if (listed < model.tree_count) {
        mask = last_trees<Last, kContiguous, D>(model, listed, window, grid.col_step, mask, scores);
      }
      for (int j = 0; j < n; ++j) {
        if (!(mask & (1 << j))) continue;
        if (found < capacity) hits[found] = CascadeHit{r, start + j, scores[j]};
        ++found;
      }
    });
    return found;
  };
  return cascade_batch::scan(
      grid, list,
      [&](List<L>& l, int r, int c0, int len) { first_segment<L, kContiguous, D>(model, first, grid, r, c0, len, l); },
      finish);
}

// The scan of a packed cascade of depth D with lane binding L (grids whose offsets do not fit
// the int32 lanes go to the scalar reference).
template <class L, int D>
int cascade_packed(const CascadePackedModel<D>& model, const CascadeGrid& grid, CascadeHit* hits, int capacity) {
  if (!cascade_batch::fits_lanes(grid)) {
    if constexpr (D == 2) return scalar::cascade_depth2(model, grid, hits, capacity);
    if constexpr (D == 3) return scalar::cascade_depth3(model, grid, hits, capacity);
    if constexpr (D == 4) return scalar::cascade_depth4(model, grid, hits, capacity);
  }
  if (grid.col_step == 1) return scan<L, true, D>(model, grid, hits, capacity);
  return scan<L, false, D>(model, grid, hits, capacity);
}

}  // namespace
}  // namespace ubd::cascade_vector

// The table entries of an ISA (its depth-2, -3 and -4 scans with the specification's
// signature), defined in the ISA's namespace over its lane binding `Lanes`.
#define UBD_CASCADE_PACKED_ENTRIES(Lanes)                                                                        \
  int cascade_depth2(const CascadeDepth2Model& model, const CascadeGrid& grid, CascadeHit* hits, int capacity) { \
    return cascade_vector::cascade_packed<Lanes>(model, grid, hits, capacity);                                   \
  }                                                                                                              \
  int cascade_depth3(const CascadeDepth3Model& model, const CascadeGrid& grid, CascadeHit* hits, int capacity) { \
    return cascade_vector::cascade_packed<Lanes>(model, grid, hits, capacity);                                   \
  }                                                                                                              \
  int cascade_depth4(const CascadeDepth4Model& model, const CascadeGrid& grid, CascadeHit* hits, int capacity) { \
    return cascade_vector::cascade_packed<Lanes>(model, grid, hits, capacity);                                   \
  }
