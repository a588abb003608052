// NEON depth-2 soft cascade (aarch64 and ARMv7), breadth-first over batches of windows
// (simd/cascade_batch.h, the same schedule as avx2/cascade_depth2.cpp with 4 lanes). Listed
// and strided windows are loaded lane by lane; ARMv7 has neither movemask nor a 128-bit
// table lookup, so the list is compacted by branch-free scalar stores. Same additions per
// window as the scalar twin.
#include <arm_neon.h>

#include "simd/cascade_batch.h"
#include "simd/cascade_kernels.h"

namespace ubd::neon {
namespace {

constexpr int kLanes = 4;
using List = cascade_batch::SurvivorList<kLanes>;
// Survivor fraction below which the first-tree stage hands over to the list (first_trees()):
// listed lanes cost a scalar load each, as with SSE4.1, whose measured best this is.
constexpr int kListRarity = 4;

// Bit j set when lane j is all ones (lanes are all ones or all zeros).
inline int lane_mask(uint32x4_t m) {
  static const std::uint32_t kBits[4] = {1u, 2u, 4u, 8u};
  const uint32x4_t bits = vandq_u32(m, vld1q_u32(kBits));
  const uint32x2_t folded = vorr_u32(vget_low_u32(bits), vget_high_u32(bits));
  return static_cast<int>(vget_lane_u32(folded, 0) | vget_lane_u32(folded, 1));
}

// Stores the live lanes of (offset, score, index) at list position `at`, in lane order;
// returns the position after them. Every lane is written (a dead one is overwritten by the
// next), so only live offsets, all of real windows, end up in the list.
inline int append_live(List& list, int at, int mask, const std::int32_t* offsets, float32x4_t score,
                       int32x4_t index) {
  float scores[kLanes];
  std::int32_t indices[kLanes];
  vst1q_f32(scores, score);
  vst1q_s32(indices, index);
  for (int j = 0; j < kLanes; ++j) {
    list.offset[at] = offsets[j];
    list.score[at] = scores[j];
    list.index[at] = indices[j];
    at += (mask >> j) & 1;
  }
  return at;
}

// The leaf each lane reaches, given its features at the tree's three split nodes.
inline float32x4_t leaf_value(const CascadeDepth2Tree& tree, float32x4_t f0, float32x4_t f1, float32x4_t f2) {
  const uint32x4_t left0 = vcltq_f32(f0, vdupq_n_f32(tree.threshold[0]));
  const uint32x4_t left1 = vcltq_f32(f1, vdupq_n_f32(tree.threshold[1]));
  const uint32x4_t left2 = vcltq_f32(f2, vdupq_n_f32(tree.threshold[2]));
  const float32x4_t under1 = vbslq_f32(left1, vdupq_n_f32(tree.leaf[0]), vdupq_n_f32(tree.leaf[1]));
  const float32x4_t under2 = vbslq_f32(left2, vdupq_n_f32(tree.leaf[2]), vdupq_n_f32(tree.leaf[3]));
  return vbslq_f32(left0, under1, under2);
}

// Lanes that pass the stage: !(h <= stage threshold), the scalar loop's test, NaN-exact.
inline uint32x4_t passes(const CascadeDepth2Tree& tree, float32x4_t h) {
  return vmvnq_u32(vcleq_f32(h, vdupq_n_f32(tree.stage_threshold)));
}

inline float32x4_t load_lanes(const float* base, const std::int32_t* offsets) {
  float32x4_t v = vdupq_n_f32(base[offsets[0]]);
  v = vsetq_lane_f32(base[offsets[1]], v, 1);
  v = vsetq_lane_f32(base[offsets[2]], v, 2);
  return vsetq_lane_f32(base[offsets[3]], v, 3);
}

inline int32x4_t lane_numbers_from(int first) {
  static const std::int32_t kLane[4] = {0, 1, 2, 3};
  return vaddq_s32(vdupq_n_s32(first), vld1q_s32(kLane));
}

// The first `first` trees of 4 windows at grid offsets `offsets`, of which the first `valid`
// count (the others must still be readable windows), survivors appended to the list.
inline void first_trees(const CascadeDepth2Model& model, int first, const float* origin, const std::int32_t* offsets,
                        int valid, int first_index, List& list) {
  const float* window = origin + offsets[0];
  const std::int32_t lane_offsets[kLanes] = {0, offsets[1] - offsets[0], offsets[2] - offsets[0],
                                             offsets[3] - offsets[0]};
  float32x4_t h = vdupq_n_f32(0.f);
  uint32x4_t alive = vcltq_s32(lane_numbers_from(0), vdupq_n_s32(valid));
  for (int t = 0; t < first; ++t) {
    const CascadeDepth2Tree& tree = model.trees[t];
    const std::uint32_t* offset = model.offsets + 3 * static_cast<std::size_t>(t);
    const float* p0 = window + offset[0];
    const float* p1 = window + offset[1];
    const float* p2 = window + offset[2];
    const float32x4_t f0 = load_lanes(p0, lane_offsets);
    const float32x4_t f1 = load_lanes(p1, lane_offsets);
    const float32x4_t f2 = load_lanes(p2, lane_offsets);
    h = vaddq_f32(h, leaf_value(tree, f0, f1, f2));
    alive = vandq_u32(alive, passes(tree, h));
  }
  list.count = append_live(list, list.count, lane_mask(alive), offsets, h, lane_numbers_from(first_index));
}

// First trees of windows (r, c0 .. c0+len-1): whole vectors of adjacent windows, then one
// lane-by-lane vector for the rest of the segment (its missing lanes repeat its first window).
template <bool kContiguous>
void first_segment(const CascadeDepth2Model& model, int first, const CascadeGrid& grid, int r, int c0, int len,
                   List& list) {
  const int step = static_cast<int>(grid.col_step);
  const int row_offset = static_cast<int>(r * grid.row_step);
  const int row_index = r * grid.cols;
  int c = c0;
  if (kContiguous) {
    // Tree by tree over the whole segment, so that each node's features stream through one
    // row of one channel (a handful of prefetch streams instead of 3 per tree).
    const int blocks = len / kLanes;
    alignas(16) float h[cascade_batch::kCapacity];
    alignas(16) std::uint32_t alive[cascade_batch::kCapacity];
    const float* row = grid.origin + row_offset + c0;
    for (int b = 0; b < blocks; ++b) {
      vst1q_f32(h + b * kLanes, vdupq_n_f32(0.f));
      vst1q_u32(alive + b * kLanes, vdupq_n_u32(0xFFFFFFFFu));
    }
    for (int t = 0; t < first; ++t) {
      const CascadeDepth2Tree& tree = model.trees[t];
      const std::uint32_t* offset = model.offsets + 3 * static_cast<std::size_t>(t);
      const float* p0 = row + offset[0];
      const float* p1 = row + offset[1];
      const float* p2 = row + offset[2];
      for (int b = 0; b < blocks; ++b) {
        const int x = b * kLanes;
        const float32x4_t next =
            vaddq_f32(vld1q_f32(h + x), leaf_value(tree, vld1q_f32(p0 + x), vld1q_f32(p1 + x), vld1q_f32(p2 + x)));
        vst1q_f32(h + x, next);
        vst1q_u32(alive + x, vandq_u32(vld1q_u32(alive + x), passes(tree, next)));
      }
    }
    for (int b = 0; b < blocks; ++b, c += kLanes) {
      const int o = row_offset + c;
      const std::int32_t offsets[kLanes] = {o, o + 1, o + 2, o + 3};
      list.count = append_live(list, list.count, lane_mask(vld1q_u32(alive + b * kLanes)), offsets,
                               vld1q_f32(h + b * kLanes), lane_numbers_from(row_index + c));
    }
  } else {
    for (; c + kLanes <= c0 + len; c += kLanes) {
      const int o = row_offset + c * step;
      const std::int32_t offsets[kLanes] = {o, o + step, o + 2 * step, o + 3 * step};
      first_trees(model, first, grid.origin, offsets, kLanes, row_index + c, list);
    }
  }
  if (c == c0 + len) return;
  const int left = c0 + len - c;
  const int o = row_offset + c * step;
  const std::int32_t offsets[kLanes] = {o, left > 1 ? o + step : o, left > 2 ? o + 2 * step : o, o};
  first_trees(model, first, grid.origin, offsets, left, row_index + c, list);
}

// Trees first .. last-1 over the list, one tree at a time, compacting in place (the write
// position never passes the read position). Entries past the end still hold window offsets
// (the list starts zeroed and only ever gets real windows), so a part-full vector reads
// nothing stray.
void list_trees(const CascadeDepth2Model& model, int first, int last, const float* origin, List& list) {
  for (int t = first; t < last && list.count > 0; ++t) {
    const CascadeDepth2Tree& tree = model.trees[t];
    const std::uint32_t* offset = model.offsets + 3 * static_cast<std::size_t>(t);
    const float* p0 = origin + offset[0];
    const float* p1 = origin + offset[1];
    const float* p2 = origin + offset[2];
    int kept = 0;
    for (int i = 0; i < list.count; i += kLanes) {
      std::int32_t offsets[kLanes];
      for (int j = 0; j < kLanes; ++j) offsets[j] = list.offset[i + j];
      const float32x4_t leaf =
          leaf_value(tree, load_lanes(p0, offsets), load_lanes(p1, offsets), load_lanes(p2, offsets));
      const float32x4_t h = vaddq_f32(vld1q_f32(list.score + i), leaf);
      const uint32x4_t valid = vcltq_s32(lane_numbers_from(i), vdupq_n_s32(list.count));
      kept = append_live(list, kept, lane_mask(vandq_u32(valid, passes(tree, h))), offsets, h,
                         vld1q_s32(list.index + i));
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
  static const std::uint32_t kBits[4] = {1u, 2u, 4u, 8u};
  const uint32x4_t lane_bits = vld1q_u32(kBits);
  uint32x4_t alive = vceqq_u32(vandq_u32(vdupq_n_u32(static_cast<std::uint32_t>(mask)), lane_bits), lane_bits);
  float32x4_t h = vld1q_f32(scores);
  for (int t = first; t < model.tree_count; ++t) {
    if ((mask & (mask - 1)) == 0) {
      vst1q_f32(scores, h);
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
    const float32x4_t f0 = kContiguous ? vld1q_f32(p0) : load_lanes(p0, lane_offsets);
    const float32x4_t f1 = kContiguous ? vld1q_f32(p1) : load_lanes(p1, lane_offsets);
    const float32x4_t f2 = kContiguous ? vld1q_f32(p2) : load_lanes(p2, lane_offsets);
    const float32x4_t next = vaddq_f32(h, leaf_value(tree, f0, f1, f2));
    h = vbslq_f32(alive, next, h);
    alive = vandq_u32(alive, passes(tree, next));
    mask = lane_mask(alive);
    if (mask == 0) return 0;
  }
  vst1q_f32(scores, h);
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

}  // namespace ubd::neon
