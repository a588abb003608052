// AVX2 depth-2 soft cascade: 8 horizontally adjacent windows per pass, one per lane.
// With col_step == 1 (stride == shrink, the usual case) a node's feature for the 8 windows is
// one unaligned load; otherwise a gather. Rejected lanes keep their score; the pass ends when
// every lane is rejected or all trees are done. Same additions per window as the scalar twin.
#include <immintrin.h>

#include "simd/cascade_kernels.h"

namespace ubd::avx2 {
namespace {

constexpr int kLanes = 8;

template <bool kContiguous>
inline __m256 load_feature(const float* p, __m256i lane_offsets) {
  if (kContiguous) return _mm256_loadu_ps(p);
  return _mm256_i32gather_ps(p, lane_offsets, 4);
}

// Scores 8 windows starting at `window` (lane j = window + j*col_step); returns the mask of
// survivors, their scores in `scores`. When a single lane is left it finishes on the scalar
// path (same additions), so one long-lived window does not keep the whole vector busy.
template <bool kContiguous>
inline int eight_windows(const CascadeDepth2Tree* trees, int tree_count, const float* window,
                         std::ptrdiff_t col_step, __m256i lane_offsets, float* scores) {
  __m256 h = _mm256_setzero_ps();
  __m256 alive = _mm256_castsi256_ps(_mm256_set1_epi32(-1));
  for (int t = 0; t < tree_count; ++t) {
    const CascadeDepth2Tree& tree = trees[t];
    const __m256 f0 = load_feature<kContiguous>(window + tree.offset[0], lane_offsets);
    const __m256 f1 = load_feature<kContiguous>(window + tree.offset[1], lane_offsets);
    const __m256 f2 = load_feature<kContiguous>(window + tree.offset[2], lane_offsets);
    const __m256 left0 = _mm256_cmp_ps(f0, _mm256_set1_ps(tree.threshold[0]), _CMP_LT_OQ);
    const __m256 left1 = _mm256_cmp_ps(f1, _mm256_set1_ps(tree.threshold[1]), _CMP_LT_OQ);
    const __m256 left2 = _mm256_cmp_ps(f2, _mm256_set1_ps(tree.threshold[2]), _CMP_LT_OQ);
    // blendv picks its second operand where the mask is set.
    const __m256 under1 = _mm256_blendv_ps(_mm256_set1_ps(tree.leaf[1]), _mm256_set1_ps(tree.leaf[0]), left1);
    const __m256 under2 = _mm256_blendv_ps(_mm256_set1_ps(tree.leaf[3]), _mm256_set1_ps(tree.leaf[2]), left2);
    const __m256 leaf = _mm256_blendv_ps(under2, under1, left0);
    const __m256 next = _mm256_add_ps(h, leaf);
    h = _mm256_blendv_ps(h, next, alive);
    // Continue while !(h <= stage threshold): the scalar loop's exit test, NaN-exact.
    alive = _mm256_and_ps(alive, _mm256_cmp_ps(next, _mm256_set1_ps(tree.stage_threshold), _CMP_NLE_UQ));
    const int mask = _mm256_movemask_ps(alive);
    if (mask == 0) break;
    if ((mask & (mask - 1)) == 0 && t + 1 < tree_count) {
      _mm256_storeu_ps(scores, h);
      const int lane = __builtin_ctz(static_cast<unsigned>(mask));
      const bool passed = scalar::cascade_depth2_resume(trees, t + 1, tree_count, window + lane * col_step,
                                                        scores[lane], &scores[lane]);
      return passed ? mask : 0;
    }
  }
  _mm256_storeu_ps(scores, h);
  return _mm256_movemask_ps(alive);
}

template <bool kContiguous>
int scan(const CascadeDepth2Tree* trees, int tree_count, const CascadeGrid& grid, CascadeHit* hits, int capacity) {
  const __m256i lane_offsets = _mm256_mullo_epi32(_mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7),
                                                  _mm256_set1_epi32(static_cast<int>(grid.col_step)));
  int found = 0;
  float scores[kLanes];
  for (int r = 0; r < grid.rows; ++r) {
    const float* row = grid.origin + r * grid.row_step;
    int c = 0;
    for (; c + kLanes <= grid.cols; c += kLanes) {
      const int mask =
          eight_windows<kContiguous>(trees, tree_count, row + c * grid.col_step, grid.col_step, lane_offsets, scores);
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

}  // namespace ubd::avx2
