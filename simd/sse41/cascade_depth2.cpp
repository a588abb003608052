// SSE4.1 depth-2 soft cascade: 4 horizontally adjacent windows per pass, one per lane
// (see avx2/cascade_depth2.cpp). Without a gather instruction, strided windows
// (col_step != 1) are loaded lane by lane.
#include <smmintrin.h>

#include "simd/cascade_kernels.h"

namespace ubd::sse41 {
namespace {

constexpr int kLanes = 4;

template <bool kContiguous>
inline __m128 load_feature(const float* p, std::ptrdiff_t step) {
  if (kContiguous) return _mm_loadu_ps(p);
  return _mm_setr_ps(p[0], p[step], p[2 * step], p[3 * step]);
}

// Lane j = window + j*step; survivors' mask returned, scores in `scores`. A single lane left
// finishes on the scalar path (same additions).
template <bool kContiguous>
inline int four_windows(const CascadeDepth2Tree* trees, int tree_count, const float* window, std::ptrdiff_t step,
                        float* scores) {
  __m128 h = _mm_setzero_ps();
  __m128 alive = _mm_castsi128_ps(_mm_set1_epi32(-1));
  for (int t = 0; t < tree_count; ++t) {
    const CascadeDepth2Tree& tree = trees[t];
    const __m128 f0 = load_feature<kContiguous>(window + tree.offset[0], step);
    const __m128 f1 = load_feature<kContiguous>(window + tree.offset[1], step);
    const __m128 f2 = load_feature<kContiguous>(window + tree.offset[2], step);
    const __m128 left0 = _mm_cmplt_ps(f0, _mm_set1_ps(tree.threshold[0]));
    const __m128 left1 = _mm_cmplt_ps(f1, _mm_set1_ps(tree.threshold[1]));
    const __m128 left2 = _mm_cmplt_ps(f2, _mm_set1_ps(tree.threshold[2]));
    const __m128 under1 = _mm_blendv_ps(_mm_set1_ps(tree.leaf[1]), _mm_set1_ps(tree.leaf[0]), left1);
    const __m128 under2 = _mm_blendv_ps(_mm_set1_ps(tree.leaf[3]), _mm_set1_ps(tree.leaf[2]), left2);
    const __m128 leaf = _mm_blendv_ps(under2, under1, left0);
    const __m128 next = _mm_add_ps(h, leaf);
    h = _mm_blendv_ps(h, next, alive);
    alive = _mm_and_ps(alive, _mm_cmpnle_ps(next, _mm_set1_ps(tree.stage_threshold)));
    const int mask = _mm_movemask_ps(alive);
    if (mask == 0) break;
    if ((mask & (mask - 1)) == 0 && t + 1 < tree_count) {
      _mm_storeu_ps(scores, h);
      const int lane = __builtin_ctz(static_cast<unsigned>(mask));
      const bool passed =
          scalar::cascade_depth2_resume(trees, t + 1, tree_count, window + lane * step, scores[lane], &scores[lane]);
      return passed ? mask : 0;
    }
  }
  _mm_storeu_ps(scores, h);
  return _mm_movemask_ps(alive);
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

}  // namespace ubd::sse41
