// AVX-512 exact 2:1 resampling: both passes of simd/resample/resample_scalar.cpp in registers, for
// axes where every output d reads samples 2d and 2d + 1 with one pair of weights for the
// whole axis (the pyramid's scale-1/2 image and each octave below it).
//
// Bit-exact with the scalar kernel: per output, the row pass' a * wx0 + b * wx1 on each of
// the two input rows, then the column pass' r0 * (wy0 * ratio) + r1 * (wy1 * ratio), every
// product and sum rounded on its own (no FMA: fp_contract_off.h), sums in the scalar order.
// Only the schedule differs: 16 outputs at a time from 32 samples of each of the two input
// rows, split into even and odd samples by two vpermt2ps, and no scratch round trip (the
// general schedule writes and re-reads a row-resampled intermediate; here it stays in
// registers). A row's last outputs (fewer than 16) use masked loads and stores, which read
// and write nothing outside the plane.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/resample/resample_half_avx512.h"

#include <cstdint>

#include "simd/lanes/first_lanes_avx512.h"
#include "simd/lanes/intrinsics_avx512.h"
#include "simd/resample/resample_axis_checks.h"

namespace ubd::avx512 {
namespace {

struct HalvingWeights {
  __m512 x0, x1;  // row pass: even and odd sample
  __m512 y0, y1;  // column pass: upper and lower row, times ratio
};

// Outputs [d, d + 16) of one row pass: lane i = p[2i] * x0 + p[2i + 1] * x1. `lo`, `hi`:
// the lanes of the two 16-sample loads that lie inside the row.
inline __m512 halve_row(const float* p, __mmask16 lo, __mmask16 hi, const HalvingWeights& w) {
  const __m512i even = _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30);
  const __m512i odd = _mm512_setr_epi32(1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 25, 27, 29, 31);
  const __m512 a = _mm512_maskz_loadu_ps(lo, p), b = _mm512_maskz_loadu_ps(hi, p + 16);
  const __m512 e = _mm512_permutex2var_ps(a, even, b), o = _mm512_permutex2var_ps(a, odd, b);
  return _mm512_add_ps(_mm512_mul_ps(e, w.x0), _mm512_mul_ps(o, w.x1));
}

// Outputs [d, d + 16) of one output row from input rows `upper` and `lower`.
inline __m512 halve_block(const float* upper, const float* lower, __mmask16 lo, __mmask16 hi, const HalvingWeights& w) {
  const __m512 r0 = halve_row(upper, lo, hi, w), r1 = halve_row(lower, lo, hi, w);
  return _mm512_add_ps(_mm512_mul_ps(r0, w.y0), _mm512_mul_ps(r1, w.y1));
}

void halve_plane(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width,
                 int height, const HalvingWeights& w) {
  const int whole = width & ~15, rest = width - whole;
  const __mmask16 all = first_lanes(16), rest_lo = first_lanes(2 * rest), rest_hi = first_lanes(2 * rest - 16);
  const __mmask16 rest_out = first_lanes(rest);
  for (int r = 0; r < height; ++r) {
    const float* upper = src + 2 * r * src_stride;
    const float* lower = upper + src_stride;
    float* out = dst + r * dst_stride;
    for (int d = 0; d < whole; d += 16)
      _mm512_storeu_ps(out + d, halve_block(upper + 2 * d, lower + 2 * d, all, all, w));
    if (rest > 0)
      _mm512_mask_storeu_ps(out + whole, rest_out,
                            halve_block(upper + 2 * whole, lower + 2 * whole, rest_lo, rest_hi, w));
  }
}

}  // namespace

bool resample_half(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride,
                   const ResampleAxis& x, const ResampleAxis& y, float ratio) {
  if (!resample_vector::is_exact_halving(x) || !resample_vector::is_exact_halving(y)) return false;
  const int width = x.dst_len, height = y.dst_len;
  // The scalar kernel reads every input before writing any output; this schedule does not.
  if (resample_vector::overlaps(src, resample_vector::plane_floats(src_stride, 2 * width, 2 * height), dst,
                                resample_vector::plane_floats(dst_stride, width, height)))
    return false;
  const HalvingWeights w{_mm512_set1_ps(x.weight[0]), _mm512_set1_ps(x.weight[1]), _mm512_set1_ps(y.weight[0] * ratio),
                         _mm512_set1_ps(y.weight[1] * ratio)};
  halve_plane(src, src_stride, dst, dst_stride, width, height, w);
  return true;
}

}  // namespace ubd::avx512
