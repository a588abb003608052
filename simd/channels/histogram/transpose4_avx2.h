// Reading 8 consecutive 4-pixel cells of a row as 4 vectors "pixel j of cells 0..7"
// (AVX2), for the kernels that reduce 4 x 4 cells (grad_hist, aggregate): keeping one
// cell per lane lets them add each cell's pixels in the scalar order (row by row, left
// to right), which a horizontal reduction would not.
#pragma once

#include <immintrin.h>

namespace ubd::avx2 {

// p points at pixel 0 of cell 0; out[j] lane c = p[4 * c + j], c = 0..7.
inline void load_cells_transposed(const float* p, __m256 out[4]) {
  // Row i of each 128-bit lane: cell i (low lane) and cell i + 4 (high lane), so that the
  // in-lane 4 x 4 transpose leaves cells 0..3 in the low lane and 4..7 in the high one.
  __m256 r[4];
  for (int i = 0; i < 4; ++i)
    r[i] = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(p + 4 * i)), _mm_loadu_ps(p + 16 + 4 * i), 1);
  const __m256 t0 = _mm256_unpacklo_ps(r[0], r[1]), t1 = _mm256_unpackhi_ps(r[0], r[1]);
  const __m256 t2 = _mm256_unpacklo_ps(r[2], r[3]), t3 = _mm256_unpackhi_ps(r[2], r[3]);
  out[0] = _mm256_castpd_ps(_mm256_unpacklo_pd(_mm256_castps_pd(t0), _mm256_castps_pd(t2)));
  out[1] = _mm256_castpd_ps(_mm256_unpackhi_pd(_mm256_castps_pd(t0), _mm256_castps_pd(t2)));
  out[2] = _mm256_castpd_ps(_mm256_unpacklo_pd(_mm256_castps_pd(t1), _mm256_castps_pd(t3)));
  out[3] = _mm256_castpd_ps(_mm256_unpackhi_pd(_mm256_castps_pd(t1), _mm256_castps_pd(t3)));
}

}  // namespace ubd::avx2
