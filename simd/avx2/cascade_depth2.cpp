// AVX2 depth-2 soft cascade, breadth-first over batches of windows (simd/cascade_batch.h):
// the first trees run on 8 adjacent windows per vector (one unaligned load per node when
// col_step == 1, else a gather), the later trees on 8 listed survivors per vector (gathers),
// the list compacted with a permutation per vector. Same additions per window as the scalar twin.
#include <immintrin.h>

#include "simd/cascade_batch.h"
#include "simd/cascade_kernels.h"

namespace ubd::avx2 {
namespace {

constexpr int kLanes = 8;
using List = cascade_batch::SurvivorList<kLanes>;
// Survivor fraction below which the first-tree stage hands over to the list (first_trees()):
// a hardware gather costs about as much as 8 scalar loads here, so the list pays off only
// once few windows are left (peds30: 1/2 was 10% slower on AcfInria, 1/16 on the trained
// models).
constexpr int kListRarity = 8;

// For each 8-bit mask of live lanes, their lane numbers packed to the front, one per byte.
struct CompressTable {
  std::uint64_t lanes[256];
};
constexpr CompressTable make_compress_table() {
  CompressTable table{};
  for (int mask = 0; mask < 256; ++mask) {
    int packed = 0;
    for (int lane = 0; lane < kLanes; ++lane)
      if (mask & (1 << lane)) table.lanes[mask] |= static_cast<std::uint64_t>(lane) << (8 * packed++);
  }
  return table;
}
constexpr CompressTable kCompress = make_compress_table();

// Stores the live lanes of (offset, score, index) at list position `at`, in lane order;
// returns the position after them. Writes a whole register: the list has kLanes of slack.
inline int append_live(List& list, int at, __m256 alive, __m256i offset, __m256 score, __m256i index) {
  const int mask = _mm256_movemask_ps(alive);
  const __m256i order =
      _mm256_cvtepu8_epi32(_mm_cvtsi64_si128(static_cast<long long>(kCompress.lanes[mask])));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(list.offset + at), _mm256_permutevar8x32_epi32(offset, order));
  _mm256_storeu_ps(list.score + at, _mm256_permutevar8x32_ps(score, order));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(list.index + at), _mm256_permutevar8x32_epi32(index, order));
  return at + __builtin_popcount(static_cast<unsigned>(mask));
}

// The leaf each lane reaches, given its features at the tree's three split nodes.
inline __m256 leaf_value(const CascadeDepth2Tree& tree, __m256 f0, __m256 f1, __m256 f2) {
  const __m256 left0 = _mm256_cmp_ps(f0, _mm256_set1_ps(tree.threshold[0]), _CMP_LT_OQ);
  const __m256 left1 = _mm256_cmp_ps(f1, _mm256_set1_ps(tree.threshold[1]), _CMP_LT_OQ);
  const __m256 left2 = _mm256_cmp_ps(f2, _mm256_set1_ps(tree.threshold[2]), _CMP_LT_OQ);
  // blendv picks its second operand where the mask is set.
  const __m256 under1 = _mm256_blendv_ps(_mm256_set1_ps(tree.leaf[1]), _mm256_set1_ps(tree.leaf[0]), left1);
  const __m256 under2 = _mm256_blendv_ps(_mm256_set1_ps(tree.leaf[3]), _mm256_set1_ps(tree.leaf[2]), left2);
  return _mm256_blendv_ps(under2, under1, left0);
}

// Lanes that pass the stage: !(h <= stage threshold), the scalar loop's test, NaN-exact.
inline __m256 passes(const CascadeDepth2Tree& tree, __m256 h) {
  return _mm256_cmp_ps(h, _mm256_set1_ps(tree.stage_threshold), _CMP_NLE_UQ);
}

inline __m256 gather(const float* base, __m256i offsets) { return _mm256_i32gather_ps(base, offsets, 4); }

// The first `first` trees of 8 windows at grid offsets `offsets` (lanes outside `valid` are
// dropped; their offsets must still be readable windows), survivors appended to the list.
inline void first_trees(const CascadeDepth2Model& model, int first, const float* origin, __m256i offsets,
                        __m256 valid, __m256i index, List& list) {
  const float* window = origin + _mm256_extract_epi32(offsets, 0);
  const __m256i lane_offsets = _mm256_sub_epi32(offsets, _mm256_set1_epi32(_mm256_extract_epi32(offsets, 0)));
  __m256 h = _mm256_setzero_ps();
  __m256 alive = valid;
  for (int t = 0; t < first; ++t) {
    const CascadeDepth2Tree& tree = model.trees[t];
    const std::uint32_t* offset = model.offsets + 3 * static_cast<std::size_t>(t);
    const float* p0 = window + offset[0];
    const float* p1 = window + offset[1];
    const float* p2 = window + offset[2];
    const __m256 f0 = gather(p0, lane_offsets);
    const __m256 f1 = gather(p1, lane_offsets);
    const __m256 f2 = gather(p2, lane_offsets);
    h = _mm256_add_ps(h, leaf_value(tree, f0, f1, f2));
    alive = _mm256_and_ps(alive, passes(tree, h));
  }
  list.count = append_live(list, list.count, alive, offsets, h, index);
}

// First trees of windows (r, c0 .. c0+len-1): whole vectors of adjacent windows, then one
// gathered vector for the rest of the segment (its missing lanes read window c0+... again).
template <bool kContiguous>
void first_segment(const CascadeDepth2Model& model, int first, const CascadeGrid& grid, int r, int c0, int len,
                   List& list) {
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i lane_steps = _mm256_mullo_epi32(lane, _mm256_set1_epi32(static_cast<int>(grid.col_step)));
  const __m256 all = _mm256_castsi256_ps(_mm256_set1_epi32(-1));
  const int row_offset = static_cast<int>(r * grid.row_step);
  const int row_index = r * grid.cols;
  int c = c0;
  if (kContiguous) {
    // Tree by tree over the whole segment, so that each node's features stream through one
    // row of one channel (a handful of prefetch streams instead of 3 per tree).
    const int blocks = len / kLanes;
    alignas(32) float h[cascade_batch::kCapacity];
    alignas(32) float alive[cascade_batch::kCapacity];
    const float* row = grid.origin + row_offset + c0;
    for (int b = 0; b < blocks; ++b) {
      _mm256_store_ps(h + b * kLanes, _mm256_setzero_ps());
      _mm256_store_ps(alive + b * kLanes, all);
    }
    for (int t = 0; t < first; ++t) {
      const CascadeDepth2Tree& tree = model.trees[t];
      const std::uint32_t* offset = model.offsets + 3 * static_cast<std::size_t>(t);
      const float* p0 = row + offset[0];
      const float* p1 = row + offset[1];
      const float* p2 = row + offset[2];
      for (int b = 0; b < blocks; ++b) {
        const int x = b * kLanes;
        const __m256 next = _mm256_add_ps(_mm256_load_ps(h + x), leaf_value(tree, _mm256_loadu_ps(p0 + x),
                                                                            _mm256_loadu_ps(p1 + x), _mm256_loadu_ps(p2 + x)));
        _mm256_store_ps(h + x, next);
        _mm256_store_ps(alive + x, _mm256_and_ps(_mm256_load_ps(alive + x), passes(tree, next)));
      }
    }
    for (int b = 0; b < blocks; ++b, c += kLanes)
      list.count = append_live(list, list.count, _mm256_load_ps(alive + b * kLanes),
                               _mm256_add_epi32(_mm256_set1_epi32(row_offset + c), lane_steps),
                               _mm256_load_ps(h + b * kLanes), _mm256_add_epi32(_mm256_set1_epi32(row_index + c), lane));
  } else {
    for (; c + kLanes <= c0 + len; c += kLanes) {
      const __m256i offsets =
          _mm256_add_epi32(_mm256_set1_epi32(row_offset + static_cast<int>(c * grid.col_step)), lane_steps);
      first_trees(model, first, grid.origin, offsets, all, _mm256_add_epi32(_mm256_set1_epi32(row_index + c), lane),
                         list);
    }
  }
  if (c == c0 + len) return;
  const __m256i in_segment = _mm256_cmpgt_epi32(_mm256_set1_epi32(c0 + len - c), lane);
  const __m256i offsets = _mm256_add_epi32(_mm256_set1_epi32(row_offset + static_cast<int>(c * grid.col_step)),
                                           _mm256_and_si256(lane_steps, in_segment));
  first_trees(model, first, grid.origin, offsets, _mm256_castsi256_ps(in_segment),
                     _mm256_add_epi32(_mm256_set1_epi32(row_index + c), lane), list);
}

// The leaf each listed lane reaches: the root's feature, then only the feature of the child
// the lane goes to (a gather costs as much as 8 loads): base + offsets + child_delta where
// the root goes right.
inline __m256 listed_leaf(const CascadeDepth2Tree& tree, const float* root, const float* left_child,
                          int right_minus_left, __m256i offsets) {
  const __m256 left0 = _mm256_cmp_ps(gather(root, offsets), _mm256_set1_ps(tree.threshold[0]), _CMP_LT_OQ);
  const __m256i child = _mm256_add_epi32(
      offsets, _mm256_andnot_si256(_mm256_castps_si256(left0), _mm256_set1_epi32(right_minus_left)));
  const __m256 child_threshold =
      _mm256_blendv_ps(_mm256_set1_ps(tree.threshold[2]), _mm256_set1_ps(tree.threshold[1]), left0);
  const __m256 left_child_side = _mm256_cmp_ps(gather(left_child, child), child_threshold, _CMP_LT_OQ);
  const __m256 under1 = _mm256_blendv_ps(_mm256_set1_ps(tree.leaf[1]), _mm256_set1_ps(tree.leaf[0]), left_child_side);
  const __m256 under2 = _mm256_blendv_ps(_mm256_set1_ps(tree.leaf[3]), _mm256_set1_ps(tree.leaf[2]), left_child_side);
  return _mm256_blendv_ps(under2, under1, left0);
}

// Trees first .. last-1 over the list, one tree at a time, compacting in place (the
// write position never passes the read position).
void list_trees(const CascadeDepth2Model& model, int first, int last, const float* origin, List& list) {
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (int t = first; t < last && list.count > 0; ++t) {
    const CascadeDepth2Tree& tree = model.trees[t];
    const std::uint32_t* offset = model.offsets + 3 * static_cast<std::size_t>(t);
    const long long delta = static_cast<long long>(offset[2]) - static_cast<long long>(offset[1]);
    const bool child_gather = delta >= -cascade_batch::kMaxLaneOffset && delta <= cascade_batch::kMaxLaneOffset;
    int kept = 0;
    for (int i = 0; i < list.count; i += kLanes) {
      const __m256i valid = _mm256_cmpgt_epi32(_mm256_set1_epi32(list.count - i), lane);
      // Lanes past the end read window 0 (always readable) and are dropped.
      const __m256i offsets =
          _mm256_and_si256(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(list.offset + i)), valid);
      const __m256 leaf =
          child_gather ? listed_leaf(tree, origin + offset[0], origin + offset[1], static_cast<int>(delta), offsets)
                       : leaf_value(tree, gather(origin + offset[0], offsets), gather(origin + offset[1], offsets),
                                    gather(origin + offset[2], offsets));
      const __m256 h = _mm256_add_ps(_mm256_loadu_ps(list.score + i), leaf);
      const __m256 alive = _mm256_and_ps(_mm256_castsi256_ps(valid), passes(tree, h));
      kept = append_live(list, kept, alive, offsets, h,
                         _mm256_loadu_si256(reinterpret_cast<const __m256i*>(list.index + i)));
    }
    list.count = kept;
  }
}

// Trees first .. tree_count-1 of 8 adjacent windows (lane j = window + j*col_step) whose
// live lanes `mask` have running scores `scores`; returns the survivors' mask, their scores
// in `scores`. Dead lanes keep their score. A single live lane finishes on the scalar path,
// so one long-lived window does not keep the whole vector busy.
template <bool kContiguous>
int last_trees(const CascadeDepth2Model& model, int first, const float* window,
               std::ptrdiff_t col_step, int mask, float* scores) {
  const __m256i lane_offsets = _mm256_mullo_epi32(_mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7),
                                                  _mm256_set1_epi32(static_cast<int>(col_step)));
  const __m256i lane_bits = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  __m256 alive = _mm256_castsi256_ps(
      _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(mask), lane_bits), lane_bits));
  __m256 h = _mm256_loadu_ps(scores);
  for (int t = first; t < model.tree_count; ++t) {
    if ((mask & (mask - 1)) == 0) {
      _mm256_storeu_ps(scores, h);
      const int lane = __builtin_ctz(static_cast<unsigned>(mask));
      const bool passed = scalar::cascade_depth2_resume(model, t, window + lane * col_step,
                                                        scores[lane], &scores[lane]);
      return passed ? mask : 0;
    }
    const CascadeDepth2Tree& tree = model.trees[t];
    const std::uint32_t* offset = model.offsets + 3 * static_cast<std::size_t>(t);
    const float* p0 = window + offset[0];
    const float* p1 = window + offset[1];
    const float* p2 = window + offset[2];
    const __m256 f0 = kContiguous ? _mm256_loadu_ps(p0) : gather(p0, lane_offsets);
    const __m256 f1 = kContiguous ? _mm256_loadu_ps(p1) : gather(p1, lane_offsets);
    const __m256 f2 = kContiguous ? _mm256_loadu_ps(p2) : gather(p2, lane_offsets);
    const __m256 next = _mm256_add_ps(h, leaf_value(tree, f0, f1, f2));
    h = _mm256_blendv_ps(h, next, alive);
    alive = _mm256_and_ps(alive, passes(tree, next));
    mask = _mm256_movemask_ps(alive);
    if (mask == 0) return 0;
  }
  _mm256_storeu_ps(scores, h);
  return mask;
}

template <bool kContiguous>
int scan(const CascadeDepth2Model& model, const CascadeGrid& grid, CascadeHit* hits, int capacity) {
  const int listed = model.tree_count < cascade_batch::kListTrees ? model.tree_count : cascade_batch::kListTrees;
  const int first = cascade_batch::first_trees(model, grid, listed, kListRarity);
  List list;
  auto finish = [&](List& l, int found) {
    list_trees(model, first, listed, grid.origin, l);
    cascade_batch::for_each_run<kLanes>(l, grid.cols, [&](int r, int start, int mask, float* scores) {
      const float* window = grid.origin + r * grid.row_step + start * grid.col_step;
      if (grid.cols < kLanes) {
        mask = scalar::cascade_depth2_resume(model, listed, window, scores[0], &scores[0]) ? 1 : 0;
      } else if (listed < model.tree_count) {
        mask = last_trees<kContiguous>(model, listed, window, grid.col_step, mask, scores);
      }
      for (int j = 0; j < kLanes; ++j) {
        if (!(mask & (1 << j))) continue;
        if (found < capacity) hits[found] = CascadeHit{r, start + j, scores[j]};
        ++found;
      }
    });
    return found;
  };
  return cascade_batch::scan(
      grid, list,
      [&](List& l, int r, int c0, int len) { first_segment<kContiguous>(model, first, grid, r, c0, len, l); },
      finish);
}

}  // namespace

int cascade_depth2(const CascadeDepth2Model& model, const CascadeGrid& grid, CascadeHit* hits, int capacity) {
  if (!cascade_batch::fits_lanes(grid)) return scalar::cascade_depth2(model, grid, hits, capacity);
  if (grid.col_step == 1) return scan<true>(model, grid, hits, capacity);
  return scan<false>(model, grid, hits, capacity);
}

}  // namespace ubd::avx2
