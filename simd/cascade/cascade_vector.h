// The depth-2 soft cascade for the vector ISAs: the breadth-first batch schedule of
// simd/cascade/cascade_batch.h written once, instantiated by the SSE4.1, AVX2, AVX-512 and NEON
// cascade_depth2.cpp files with their lane binding. Include it only from those files.
//
// Every window gets the additions of simd/cascade/cascade_depth2_scalar.cpp (the specification) in
// the same order and stops at the same tree, so scores are bit-exact; survivors come out in
// row-major order.
//
// The lane binding L provides (V: float vector, M: lane mask, I: kLanes int32 window offsets
// or indices, opaque to the schedule, which only makes them and hands them back):
//   static constexpr int kLanes;
//   using Last = ...;                   // the binding of the last-tree stage: L itself, or a
//                                       // narrower one (adjacent windows of a few clustered
//                                       // survivors: a wide vector runs mostly dead lanes)
//   static constexpr int kListRarity;   // first_trees() hand-over fraction, see cascade_batch.h
//   static constexpr bool kGatherChild; // listed windows load the root, then only the child
//                                       // they go to (worth it where a gather costs as much
//                                       // as kLanes loads); needs add_unless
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

#include "simd/cascade/cascade_batch.h"
#include "simd/cascade_kernels.h"

namespace ubd::cascade_vector {
// Internal linkage: each ISA's file compiles its own copy with its own instruction set flags.
namespace {

template <class L>
using List = cascade_batch::SurvivorList<L::kLanes>;

// Node n of tree t is read at window + offsets[3*t + n].
inline const std::uint32_t* node_offsets(const CascadeDepth2Model& model, int t) {
  return model.offsets + 3 * static_cast<std::size_t>(t);
}

// The leaf each lane reaches, given its features at the tree's three split nodes.
template <class L>
inline typename L::V leaf_value(const CascadeDepth2Tree& tree, typename L::V f0, typename L::V f1, typename L::V f2) {
  const auto left0 = L::less(f0, L::splat(tree.threshold[0]));
  const auto left1 = L::less(f1, L::splat(tree.threshold[1]));
  const auto left2 = L::less(f2, L::splat(tree.threshold[2]));
  const auto under1 = L::select(left1, L::splat(tree.leaf[0]), L::splat(tree.leaf[1]));
  const auto under2 = L::select(left2, L::splat(tree.leaf[2]), L::splat(tree.leaf[3]));
  return L::select(left0, under1, under2);
}

// Lanes that pass the stage: !(h <= stage threshold), the scalar loop's test, NaN-exact.
template <class L>
inline typename L::M passes(const CascadeDepth2Tree& tree, typename L::V h) {
  return L::above(h, L::splat(tree.stage_threshold));
}

// The first `first` trees of kLanes windows at grid offsets `offsets` (lanes outside `valid`
// are dropped; their offsets must still be windows of the grid), survivors appended to the list.
template <class L>
inline void gathered_first_trees(const CascadeDepth2Model& model, int first, const float* origin, typename L::I offsets,
                                 typename L::M valid, typename L::I index, List<L>& list) {
  auto h = L::zero();
  auto alive = valid;
  for (int t = 0; t < first; ++t) {
    const CascadeDepth2Tree& tree = model.trees[t];
    const std::uint32_t* offset = node_offsets(model, t);
    h = L::add(h, leaf_value<L>(tree, L::gather(origin + offset[0], offsets), L::gather(origin + offset[1], offsets),
                                L::gather(origin + offset[2], offsets)));
    alive = L::both(alive, passes<L>(tree, h));
  }
  list.count = L::append_live(list, list.count, alive, offsets, h, index);
}

// First trees of windows (r, c0 .. c0+len-1): whole vectors of adjacent windows, then the
// rest of the segment in one more vector: with contiguous windows, the vector of the row's
// kLanes windows that ends at the segment end, the lanes already covered masked off (plain
// loads instead of a gather); else, or in rows narrower than a vector, a gathered vector
// whose missing lanes repeat window c.
template <class L, bool kContiguous>
void first_segment(const CascadeDepth2Model& model, int first, const CascadeGrid& grid, int r, int c0, int len,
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
    // Tree by tree over the whole segment, so that each node's features stream through one
    // row of one channel (a handful of prefetch streams instead of 3 per tree).
    const float* row = grid.origin + row_offset + c0;
    for (int t = 0; t < first; ++t) {
      const CascadeDepth2Tree& tree = model.trees[t];
      const std::uint32_t* offset = node_offsets(model, t);
      const float* p0 = row + offset[0];
      const float* p1 = row + offset[1];
      const float* p2 = row + offset[2];
      const auto advance = [&](int x, typename L::V& hx, typename L::M& alive_x) {
        hx = L::add(hx, leaf_value<L>(tree, L::load(p0 + x), L::load(p1 + x), L::load(p2 + x)));
        alive_x = L::both(alive_x, passes<L>(tree, hx));
      };
      for (int b = 0; b < blocks; ++b) advance(b * n, h[b], alive[b]);
      if (overlap) advance(len - n, h[blocks], alive[blocks]);
    }
    for (int b = 0; b < vectors; ++b) {
      const int x = b < blocks ? b * n : len - n;
      list.count = L::append_live(list, list.count, alive[b], L::iota(row_offset + c0 + x), h[b],
                                  L::iota(row_index + c0 + x));
    }
    if (overlap || left == 0) return;
    c += blocks * n;
  } else {
    for (; c + n <= c0 + len; c += n)
      gathered_first_trees<L>(model, first, grid.origin, L::strided(row_offset + c * step, step, n), L::all(),
                              L::iota(row_index + c), list);
  }
  if (c == c0 + len) return;
  const int left = c0 + len - c;
  gathered_first_trees<L>(model, first, grid.origin, L::strided(row_offset + c * step, step, left),
                          L::first_lanes(left), L::iota(row_index + c), list);
}

// The leaf each listed lane reaches, loading the root's feature and then only that of the
// child the lane goes to: base + offsets + right_minus_left where the root goes right.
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

// The leaf of one tree for listed windows at grid offsets `offsets`.
template <class L>
inline typename L::V listed_leaf(const CascadeDepth2Tree& tree, const float* const node[3], bool child_gather,
                                 int right_minus_left, typename L::I offsets) {
  if constexpr (L::kGatherChild) {
    if (child_gather) return child_gathered_leaf<L>(tree, node[0], node[1], right_minus_left, offsets);
  }
  return leaf_value<L>(tree, L::gather(node[0], offsets), L::gather(node[1], offsets), L::gather(node[2], offsets));
}

// Trees first .. last-1 over the list, one tree at a time, compacting in place (the write
// position never passes the read position, and entries past the end are windows too, see
// append_live).
template <class L>
void list_trees(const CascadeDepth2Model& model, int first, int last, const float* origin, List<L>& list) {
  constexpr int n = L::kLanes;
  for (int t = first; t < last && list.count > 0; ++t) {
    const CascadeDepth2Tree& tree = model.trees[t];
    const std::uint32_t* offset = node_offsets(model, t);
    const float* const node[3] = {origin + offset[0], origin + offset[1], origin + offset[2]};
    // The child offset difference is added in int32 lanes: only when it keeps them int32.
    const long long delta = static_cast<long long>(offset[2]) - static_cast<long long>(offset[1]);
    const bool child_gather = delta >= -cascade_batch::kMaxLaneOffset && delta <= cascade_batch::kMaxLaneOffset;
    int kept = 0;
    for (int i = 0; i < list.count; i += n) {
      const auto valid = L::first_lanes(list.count - i);
      const auto offsets = L::listed_offsets(list.offset + i, valid);
      const auto h = L::add(L::load(list.score + i),
                            listed_leaf<L>(tree, node, child_gather, static_cast<int>(delta), offsets));
      kept = L::append_live(list, kept, L::both(valid, passes<L>(tree, h)), offsets, h,
                            L::load_offsets(list.index + i));
    }
    list.count = kept;
  }
}

// Trees first .. tree_count-1 of kLanes adjacent windows (lane j = window + j*col_step) whose
// live lanes `mask` have running scores `scores`; returns the survivors' mask, their scores
// in `scores`. Dead lanes keep their score. A single live lane finishes on the scalar path,
// so one long-lived window does not keep the whole vector busy.
template <class L, bool kContiguous>
int last_trees(const CascadeDepth2Model& model, int first, const float* window, std::ptrdiff_t col_step, int mask,
               float* scores) {
  const auto lane_offsets = L::strided(0, static_cast<int>(col_step), L::kLanes);
  auto alive = L::from_bits(mask);
  auto h = L::load(scores);
  for (int t = first; t < model.tree_count; ++t) {
    if ((mask & (mask - 1)) == 0) {
      L::store(scores, h);
      const int lane = __builtin_ctz(static_cast<unsigned>(mask));
      const bool passed = scalar::cascade_depth2_resume(model, t, window + lane * col_step, scores[lane],
                                                        &scores[lane]);
      return passed ? mask : 0;
    }
    const CascadeDepth2Tree& tree = model.trees[t];
    const std::uint32_t* offset = node_offsets(model, t);
    const float* p0 = window + offset[0];
    const float* p1 = window + offset[1];
    const float* p2 = window + offset[2];
    const auto f0 = kContiguous ? L::load(p0) : L::gather(p0, lane_offsets);
    const auto f1 = kContiguous ? L::load(p1) : L::gather(p1, lane_offsets);
    const auto f2 = kContiguous ? L::load(p2) : L::gather(p2, lane_offsets);
    const auto next = L::add(h, leaf_value<L>(tree, f0, f1, f2));
    h = L::select(alive, next, h);
    alive = L::both(alive, passes<L>(tree, next));
    mask = L::bits(alive);
    if (mask == 0) return 0;
  }
  L::store(scores, h);
  return mask;
}

template <class L, bool kContiguous>
int scan(const CascadeDepth2Model& model, const CascadeGrid& grid, CascadeHit* hits, int capacity) {
  using Last = typename L::Last;
  constexpr int n = Last::kLanes;
  const int listed = model.tree_count < cascade_batch::kListTrees ? model.tree_count : cascade_batch::kListTrees;
  const int first = cascade_batch::first_trees(model, grid, listed, L::kListRarity);
  List<L> list;
  auto finish = [&](List<L>& l, int found) {
    list_trees<L>(model, first, listed, grid.origin, l);
    cascade_batch::for_each_run<n>(l, grid.cols, [&](int r, int start, int mask, float* scores) {
      const float* window = grid.origin + r * grid.row_step + start * grid.col_step;
      if (grid.cols < n) {
        mask = scalar::cascade_depth2_resume(model, listed, window, scores[0], &scores[0]) ? 1 : 0;
      } else if (listed < model.tree_count) {
        mask = last_trees<Last, kContiguous>(model, listed, window, grid.col_step, mask, scores);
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
      [&](List<L>& l, int r, int c0, int len) { first_segment<L, kContiguous>(model, first, grid, r, c0, len, l); },
      finish);
}

template <class L>
int cascade_depth2(const CascadeDepth2Model& model, const CascadeGrid& grid, CascadeHit* hits, int capacity) {
  if (!cascade_batch::fits_lanes(grid)) return scalar::cascade_depth2(model, grid, hits, capacity);
  if (grid.col_step == 1) return scan<L, true>(model, grid, hits, capacity);
  return scan<L, false>(model, grid, hits, capacity);
}

}  // namespace
}  // namespace ubd::cascade_vector
