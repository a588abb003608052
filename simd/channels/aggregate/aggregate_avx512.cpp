// AVX-512 block sums for shrink = 4 (the engine's), 16 cells at a time with one cell per
// lane (in a permuted order, restored before the store), the row tail as one vector of
// masked loads and a masked store; other shrink factors go to scalar.
// Bit-exact with scalar: each block row is summed left to right (((p0 + p1) + p2) + p3),
// the block rows top to bottom, then one multiply.
#include "simd/lanes/fp_contract_off_avx2.h"  // first: the same rule as the AVX2 files (see there)

#include "simd/channels/table/channel_kernels_avx512.h"
#include "simd/lanes/intrinsics_avx512.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::avx512 {
namespace {

// The first `cells` (1..16) cells at p (4 floats each) as 4 vectors "pixel j of every
// cell", in the cell order of an in-lane 4 x 4 transpose: element 4L + i of out[j] is pixel
// j of cell 4i + L (128-bit lane L of load k holds cell 4k + L). In-lane shuffles only (8
// per 16 cells, against 8 two-source cross-lane permutes for the natural order); the sums
// are per lane, so the order is undone once per output vector (cell_order). Floats past
// the cells are not read (masked loads) and count as 0.
template <bool kAllCells>
inline void load_cells_lane_transposed(const float* p, int cells, __m512 out[4]) {
  __m512 a[4];
  for (int k = 0; k < 4; ++k) {
    if (kAllCells) {
      a[k] = _mm512_loadu_ps(p + 16 * k);
    } else {
      const int floats = cells * 4 - 16 * k;
      const __mmask16 m = floats >= 16 ? __mmask16(0xffff) : floats <= 0 ? __mmask16(0) : __mmask16((1u << floats) - 1);
      a[k] = _mm512_maskz_loadu_ps(m, p + 16 * k);
    }
  }
  const __m512 t0 = _mm512_unpacklo_ps(a[0], a[1]), t1 = _mm512_unpackhi_ps(a[0], a[1]);
  const __m512 t2 = _mm512_unpacklo_ps(a[2], a[3]), t3 = _mm512_unpackhi_ps(a[2], a[3]);
  out[0] = _mm512_castpd_ps(_mm512_unpacklo_pd(_mm512_castps_pd(t0), _mm512_castps_pd(t2)));
  out[1] = _mm512_castpd_ps(_mm512_unpackhi_pd(_mm512_castps_pd(t0), _mm512_castps_pd(t2)));
  out[2] = _mm512_castpd_ps(_mm512_unpacklo_pd(_mm512_castps_pd(t1), _mm512_castps_pd(t3)));
  out[3] = _mm512_castpd_ps(_mm512_unpackhi_pd(_mm512_castps_pd(t1), _mm512_castps_pd(t3)));
}

// Cell c = 4i + L is element 4L + i of the lane-transposed vectors.
inline __m512i cell_order() {
  return _mm512_setr_epi32(0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15);
}

// The multiplied 4 x 4 block sums of `cells` cells whose top block row starts at p, in
// natural cell order (lanes past `cells` hold 0).
template <bool kAllCells>
inline __m512 block_sums(const float* p, std::ptrdiff_t stride, int cells, __m512 mult, __m512i order) {
  __m512 acc = _mm512_setzero_ps();
  for (int r = 0; r < 4; ++r) {
    __m512 px[4];
    load_cells_lane_transposed<kAllCells>(p + r * stride, cells, px);
    const __m512 row_sum = _mm512_add_ps(_mm512_add_ps(_mm512_add_ps(px[0], px[1]), px[2]), px[3]);
    acc = r == 0 ? row_sum : _mm512_add_ps(acc, row_sum);
  }
  return _mm512_permutexvar_ps(order, _mm512_mul_ps(acc, mult));
}

}  // namespace

void aggregate(const float* src, std::ptrdiff_t src_stride, int cells_w, int cells_h, int shrink,
               float multiplier, float* dst, std::ptrdiff_t dst_stride) {
  if (shrink != 4) {
    scalar::aggregate(src, src_stride, cells_w, cells_h, shrink, multiplier, dst, dst_stride);
    return;
  }
  const __m512 mult = _mm512_set1_ps(multiplier);
  const __m512i order = cell_order();
  for (int cy = 0; cy < cells_h; ++cy) {
    float* out = dst + cy * dst_stride;
    const float* block_rows = src + static_cast<std::ptrdiff_t>(cy) * 4 * src_stride;
    int cx = 0;
    for (; cx + 16 <= cells_w; cx += 16)
      _mm512_storeu_ps(out + cx, block_sums<true>(block_rows + cx * 4, src_stride, 16, mult, order));
    if (cx < cells_w) {
      const int cells = cells_w - cx;
      _mm512_mask_storeu_ps(out + cx, static_cast<__mmask16>((1u << cells) - 1),
                            block_sums<false>(block_rows + cx * 4, src_stride, cells, mult, order));
    }
  }
}

}  // namespace ubd::avx512
