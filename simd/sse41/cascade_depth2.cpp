// SSE4.1 depth-2 soft cascade, breadth-first over batches of windows (simd/cascade_batch.h,
// the same schedule as avx2/cascade_depth2.cpp with 4 lanes). Without a gather instruction,
// listed windows and strided windows (col_step != 1) are loaded lane by lane; the list is
// compacted with a byte shuffle per vector. Same additions per window as the scalar twin.
#include <smmintrin.h>

#include "simd/cascade_batch.h"
#include "simd/cascade_kernels.h"

namespace ubd::sse41 {
namespace {

constexpr int kLanes = 4;
using List = cascade_batch::SurvivorList<kLanes>;
// Survivor fraction below which the first-tree stage hands over to the list (first_trees()):
// listed lanes cost a scalar load each (peds30: 1/4 best; 1/8 was 10% slower on AcfInria).
constexpr int kListRarity = 4;

// For each 4-bit mask of live lanes, the pshufb control that packs their 32-bit lanes to the
// front (the rest repeat lane 0, so every lane of a stored offset vector is still a window).
struct CompressTable {
  alignas(16) std::uint8_t bytes[16][16];
};
constexpr CompressTable make_compress_table() {
  CompressTable table{};
  for (int mask = 0; mask < 16; ++mask) {
    int packed = 0;
    for (int lane = 0; lane < kLanes; ++lane) {
      if (!(mask & (1 << lane))) continue;
      for (int b = 0; b < 4; ++b) table.bytes[mask][4 * packed + b] = static_cast<std::uint8_t>(4 * lane + b);
      ++packed;
    }
    for (; packed < kLanes; ++packed)
      for (int b = 0; b < 4; ++b) table.bytes[mask][4 * packed + b] = static_cast<std::uint8_t>(b);
  }
  return table;
}
constexpr CompressTable kCompress = make_compress_table();

// Stores the live lanes of (offset, score, index) at list position `at`, in lane order;
// returns the position after them. Writes a whole register: the list has kLanes of slack.
inline int append_live(List& list, int at, __m128 alive, __m128i offset, __m128 score, __m128i index) {
  const int mask = _mm_movemask_ps(alive);
  const __m128i order = _mm_load_si128(reinterpret_cast<const __m128i*>(kCompress.bytes[mask]));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(list.offset + at), _mm_shuffle_epi8(offset, order));
  _mm_storeu_ps(list.score + at, _mm_castsi128_ps(_mm_shuffle_epi8(_mm_castps_si128(score), order)));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(list.index + at), _mm_shuffle_epi8(index, order));
  return at + __builtin_popcount(static_cast<unsigned>(mask));
}

// The leaf each lane reaches, given its features at the tree's three split nodes.
inline __m128 leaf_value(const CascadeDepth2Tree& tree, __m128 f0, __m128 f1, __m128 f2) {
  const __m128 left0 = _mm_cmplt_ps(f0, _mm_set1_ps(tree.threshold[0]));
  const __m128 left1 = _mm_cmplt_ps(f1, _mm_set1_ps(tree.threshold[1]));
  const __m128 left2 = _mm_cmplt_ps(f2, _mm_set1_ps(tree.threshold[2]));
  const __m128 under1 = _mm_blendv_ps(_mm_set1_ps(tree.leaf[1]), _mm_set1_ps(tree.leaf[0]), left1);
  const __m128 under2 = _mm_blendv_ps(_mm_set1_ps(tree.leaf[3]), _mm_set1_ps(tree.leaf[2]), left2);
  return _mm_blendv_ps(under2, under1, left0);
}

// Lanes that pass the stage: !(h <= stage threshold), the scalar loop's test, NaN-exact.
inline __m128 passes(const CascadeDepth2Tree& tree, __m128 h) {
  return _mm_cmpnle_ps(h, _mm_set1_ps(tree.stage_threshold));
}

inline __m128 load_lanes(const float* base, const std::int32_t* offsets) {
  return _mm_setr_ps(base[offsets[0]], base[offsets[1]], base[offsets[2]], base[offsets[3]]);
}

// The first `first` trees of 4 windows at grid offsets `offsets` (lanes outside `valid` are
// dropped; their offsets must still be readable windows), survivors appended to the list.
inline void first_trees(const CascadeDepth2Model& model, int first, const float* origin, const std::int32_t* offsets,
                        __m128 valid, __m128i index, List& list) {
  const float* window = origin + offsets[0];
  const std::int32_t lane_offsets[kLanes] = {0, offsets[1] - offsets[0], offsets[2] - offsets[0],
                                             offsets[3] - offsets[0]};
  __m128 h = _mm_setzero_ps();
  __m128 alive = valid;
  for (int t = 0; t < first; ++t) {
    const CascadeDepth2Tree& tree = model.trees[t];
    const std::uint32_t* offset = model.offsets + 3 * static_cast<std::size_t>(t);
    const float* p0 = window + offset[0];
    const float* p1 = window + offset[1];
    const float* p2 = window + offset[2];
    const __m128 f0 = load_lanes(p0, lane_offsets);
    const __m128 f1 = load_lanes(p1, lane_offsets);
    const __m128 f2 = load_lanes(p2, lane_offsets);
    h = _mm_add_ps(h, leaf_value(tree, f0, f1, f2));
    alive = _mm_and_ps(alive, passes(tree, h));
  }
  list.count =
      append_live(list, list.count, alive, _mm_loadu_si128(reinterpret_cast<const __m128i*>(offsets)), h, index);
}

// First trees of windows (r, c0 .. c0+len-1): whole vectors of adjacent windows, then one
// lane-by-lane vector for the rest of the segment (its missing lanes repeat its first window).
template <bool kContiguous>
void first_segment(const CascadeDepth2Model& model, int first, const CascadeGrid& grid, int r, int c0, int len,
                   List& list) {
  const __m128i lane = _mm_setr_epi32(0, 1, 2, 3);
  const __m128 all = _mm_castsi128_ps(_mm_set1_epi32(-1));
  const int step = static_cast<int>(grid.col_step);
  const int row_offset = static_cast<int>(r * grid.row_step);
  const int row_index = r * grid.cols;
  int c = c0;
  if (kContiguous) {
    // Tree by tree over the whole segment, so that each node's features stream through one
    // row of one channel (a handful of prefetch streams instead of 3 per tree).
    const int blocks = len / kLanes;
    alignas(16) float h[cascade_batch::kCapacity];
    alignas(16) float alive[cascade_batch::kCapacity];
    const float* row = grid.origin + row_offset + c0;
    for (int b = 0; b < blocks; ++b) {
      _mm_store_ps(h + b * kLanes, _mm_setzero_ps());
      _mm_store_ps(alive + b * kLanes, all);
    }
    for (int t = 0; t < first; ++t) {
      const CascadeDepth2Tree& tree = model.trees[t];
      const std::uint32_t* offset = model.offsets + 3 * static_cast<std::size_t>(t);
      const float* p0 = row + offset[0];
      const float* p1 = row + offset[1];
      const float* p2 = row + offset[2];
      for (int b = 0; b < blocks; ++b) {
        const int x = b * kLanes;
        const __m128 next = _mm_add_ps(_mm_load_ps(h + x),
                                       leaf_value(tree, _mm_loadu_ps(p0 + x), _mm_loadu_ps(p1 + x), _mm_loadu_ps(p2 + x)));
        _mm_store_ps(h + x, next);
        _mm_store_ps(alive + x, _mm_and_ps(_mm_load_ps(alive + x), passes(tree, next)));
      }
    }
    for (int b = 0; b < blocks; ++b, c += kLanes)
      list.count = append_live(list, list.count, _mm_load_ps(alive + b * kLanes),
                               _mm_add_epi32(_mm_set1_epi32(row_offset + c), lane), _mm_load_ps(h + b * kLanes),
                               _mm_add_epi32(_mm_set1_epi32(row_index + c), lane));
  } else {
    for (; c + kLanes <= c0 + len; c += kLanes) {
      const int o = row_offset + c * step;
      const std::int32_t offsets[kLanes] = {o, o + step, o + 2 * step, o + 3 * step};
      first_trees(model, first, grid.origin, offsets, all, _mm_add_epi32(_mm_set1_epi32(row_index + c), lane),
                         list);
    }
  }
  if (c == c0 + len) return;
  const int left = c0 + len - c;
  const int o = row_offset + c * step;
  const std::int32_t offsets[kLanes] = {o, left > 1 ? o + step : o, left > 2 ? o + 2 * step : o, o};
  first_trees(model, first, grid.origin, offsets, _mm_castsi128_ps(_mm_cmpgt_epi32(_mm_set1_epi32(left), lane)),
                     _mm_add_epi32(_mm_set1_epi32(row_index + c), lane), list);
}

// Trees first .. last-1 over the list, one tree at a time, compacting in place (the write
// position never passes the read position). Entries past the end still hold window offsets
// (every store writes offsets of real windows), so a part-full vector reads nothing stray.
void list_trees(const CascadeDepth2Model& model, int first, int last, const float* origin, List& list) {
  const __m128i lane = _mm_setr_epi32(0, 1, 2, 3);
  for (int t = first; t < last && list.count > 0; ++t) {
    const CascadeDepth2Tree& tree = model.trees[t];
    const std::uint32_t* offset = model.offsets + 3 * static_cast<std::size_t>(t);
    const float* p0 = origin + offset[0];
    const float* p1 = origin + offset[1];
    const float* p2 = origin + offset[2];
    int kept = 0;
    for (int i = 0; i < list.count; i += kLanes) {
      const std::int32_t* offsets = list.offset + i;
      const __m128i offset_vector = _mm_loadu_si128(reinterpret_cast<const __m128i*>(offsets));
      const __m128 leaf = leaf_value(tree, load_lanes(p0, offsets), load_lanes(p1, offsets), load_lanes(p2, offsets));
      const __m128 h = _mm_add_ps(_mm_loadu_ps(list.score + i), leaf);
      const __m128 valid = _mm_castsi128_ps(_mm_cmpgt_epi32(_mm_set1_epi32(list.count - i), lane));
      kept = append_live(list, kept, _mm_and_ps(valid, passes(tree, h)), offset_vector, h,
                         _mm_loadu_si128(reinterpret_cast<const __m128i*>(list.index + i)));
    }
    list.count = kept;
  }
}

// Trees first .. tree_count-1 of 4 adjacent windows (lane j = window + j*step) whose live
// lanes `mask` have running scores `scores`; returns the survivors' mask, their scores in
// `scores`. Dead lanes keep their score. A single live lane finishes on the scalar path.
template <bool kContiguous>
int last_trees(const CascadeDepth2Model& model, int first, const float* window, std::ptrdiff_t step,
               int mask, float* scores) {
  const std::int32_t s = static_cast<std::int32_t>(step);
  const std::int32_t lane_offsets[kLanes] = {0, s, 2 * s, 3 * s};
  const __m128i lane_bits = _mm_setr_epi32(1, 2, 4, 8);
  __m128 alive = _mm_castsi128_ps(_mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(mask), lane_bits), lane_bits));
  __m128 h = _mm_loadu_ps(scores);
  for (int t = first; t < model.tree_count; ++t) {
    if ((mask & (mask - 1)) == 0) {
      _mm_storeu_ps(scores, h);
      const int lane = __builtin_ctz(static_cast<unsigned>(mask));
      const bool passed =
          scalar::cascade_depth2_resume(model, t, window + lane * step, scores[lane], &scores[lane]);
      return passed ? mask : 0;
    }
    const CascadeDepth2Tree& tree = model.trees[t];
    const std::uint32_t* offset = model.offsets + 3 * static_cast<std::size_t>(t);
    const float* p0 = window + offset[0];
    const float* p1 = window + offset[1];
    const float* p2 = window + offset[2];
    const __m128 f0 = kContiguous ? _mm_loadu_ps(p0) : load_lanes(p0, lane_offsets);
    const __m128 f1 = kContiguous ? _mm_loadu_ps(p1) : load_lanes(p1, lane_offsets);
    const __m128 f2 = kContiguous ? _mm_loadu_ps(p2) : load_lanes(p2, lane_offsets);
    const __m128 next = _mm_add_ps(h, leaf_value(tree, f0, f1, f2));
    h = _mm_blendv_ps(h, next, alive);
    alive = _mm_and_ps(alive, passes(tree, next));
    mask = _mm_movemask_ps(alive);
    if (mask == 0) return 0;
  }
  _mm_storeu_ps(scores, h);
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

}  // namespace ubd::sse41
