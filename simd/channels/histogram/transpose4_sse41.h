// Reading 4 consecutive 4-pixel cells of a row as 4 vectors "pixel j of cells 0..3"
// (SSE4.1), for the kernels that reduce 4 x 4 cells (grad_hist, aggregate): one cell per
// lane lets them add each cell's pixels in the scalar order (row by row, left to right),
// which a horizontal reduction would not.
#pragma once

#include <smmintrin.h>

namespace ubd::sse41 {

// p points at pixel 0 of cell 0; out[j] lane c = p[4 * c + j], c = 0..3.
inline void load_cells_transposed(const float* p, __m128 out[4]) {
  __m128 r0 = _mm_loadu_ps(p), r1 = _mm_loadu_ps(p + 4), r2 = _mm_loadu_ps(p + 8), r3 = _mm_loadu_ps(p + 12);
  _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
  out[0] = r0;
  out[1] = r1;
  out[2] = r2;
  out[3] = r3;
}

}  // namespace ubd::sse41
