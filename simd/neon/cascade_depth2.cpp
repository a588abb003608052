// NEON depth-2 soft cascade (aarch64 and ARMv7): 4 horizontally adjacent windows per pass,
// one per lane (see avx2/cascade_depth2.cpp). Strided windows are loaded lane by lane.
#include <arm_neon.h>

#include "simd/cascade_kernels.h"

namespace ubd::neon {
namespace {

constexpr int kLanes = 4;

// Bit j set when lane j is all ones (lanes are all ones or all zeros); ARMv7 has no movemask.
inline int lane_mask(uint32x4_t m) {
  static const std::uint32_t kBits[4] = {1u, 2u, 4u, 8u};
  const uint32x4_t bits = vandq_u32(m, vld1q_u32(kBits));
  const uint32x2_t folded = vorr_u32(vget_low_u32(bits), vget_high_u32(bits));
  return static_cast<int>(vget_lane_u32(folded, 0) | vget_lane_u32(folded, 1));
}

template <bool kContiguous>
inline float32x4_t load_feature(const float* p, std::ptrdiff_t step) {
  if (kContiguous) return vld1q_f32(p);
  float32x4_t v = vdupq_n_f32(p[0]);
  v = vsetq_lane_f32(p[step], v, 1);
  v = vsetq_lane_f32(p[2 * step], v, 2);
  return vsetq_lane_f32(p[3 * step], v, 3);
}

// Lane j = window + j*step. Returns the survivors as a bit mask, their scores in `scores`.
// A single lane left finishes on the scalar path (same additions).
template <bool kContiguous>
inline int four_windows(const CascadeDepth2Tree* trees, int tree_count, const float* window, std::ptrdiff_t step,
                        float* scores) {
  float32x4_t h = vdupq_n_f32(0.f);
  uint32x4_t alive = vdupq_n_u32(0xFFFFFFFFu);
  for (int t = 0; t < tree_count; ++t) {
    const CascadeDepth2Tree& tree = trees[t];
    const float32x4_t f0 = load_feature<kContiguous>(window + tree.offset[0], step);
    const float32x4_t f1 = load_feature<kContiguous>(window + tree.offset[1], step);
    const float32x4_t f2 = load_feature<kContiguous>(window + tree.offset[2], step);
    const uint32x4_t left0 = vcltq_f32(f0, vdupq_n_f32(tree.threshold[0]));
    const uint32x4_t left1 = vcltq_f32(f1, vdupq_n_f32(tree.threshold[1]));
    const uint32x4_t left2 = vcltq_f32(f2, vdupq_n_f32(tree.threshold[2]));
    const float32x4_t under1 = vbslq_f32(left1, vdupq_n_f32(tree.leaf[0]), vdupq_n_f32(tree.leaf[1]));
    const float32x4_t under2 = vbslq_f32(left2, vdupq_n_f32(tree.leaf[2]), vdupq_n_f32(tree.leaf[3]));
    const float32x4_t leaf = vbslq_f32(left0, under1, under2);
    const float32x4_t next = vaddq_f32(h, leaf);
    h = vbslq_f32(alive, next, h);
    // Continue while !(h <= stage threshold), NaN-exact like the scalar exit test.
    alive = vandq_u32(alive, vmvnq_u32(vcleq_f32(next, vdupq_n_f32(tree.stage_threshold))));
    const int mask = lane_mask(alive);
    if (mask == 0) break;
    if ((mask & (mask - 1)) == 0 && t + 1 < tree_count) {
      vst1q_f32(scores, h);
      const int lane = __builtin_ctz(static_cast<unsigned>(mask));
      const bool passed =
          scalar::cascade_depth2_resume(trees, t + 1, tree_count, window + lane * step, scores[lane], &scores[lane]);
      return passed ? mask : 0;
    }
  }
  vst1q_f32(scores, h);
  return lane_mask(alive);
}

template <bool kContiguous>
int scan(const CascadeDepth2Tree* trees, int tree_count, const CascadeGrid& grid, CascadeHit* hits, int capacity) {
  int found = 0;
  float scores[kLanes];
  for (int r = 0; r < grid.rows; ++r) {
    const float* row = grid.origin + r * grid.row_step;
    int c = 0;
    for (; c + kLanes <= grid.cols; c += kLanes) {
      const int mask = four_windows<kContiguous>(trees, tree_count, row + c * grid.col_step, grid.col_step, scores);
      if (mask == 0) continue;
      for (int j = 0; j < kLanes; ++j) {
        if (!(mask & (1 << j))) continue;
        if (found < capacity) hits[found] = CascadeHit{r, c + j, scores[j]};
        ++found;
      }
    }
    for (; c < grid.cols; ++c) {
      float h;
      if (!scalar::cascade_depth2_window(trees, tree_count, row + c * grid.col_step, &h)) continue;
      if (found < capacity) hits[found] = CascadeHit{r, c, h};
      ++found;
    }
  }
  return found;
}

}  // namespace

int cascade_depth2(const CascadeDepth2Tree* trees, int tree_count, const CascadeGrid& grid, CascadeHit* hits,
                   int capacity) {
  if (grid.col_step == 1) return scan<true>(trees, tree_count, grid, hits, capacity);
  return scan<false>(trees, tree_count, grid, hits, capacity);
}

}  // namespace ubd::neon
