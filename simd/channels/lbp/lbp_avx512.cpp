// AVX-512 rotation-invariant uniform LBP: 16 interior pixels of a row at a time (the border
// columns and the row tail through the scalar span).
//
// The pattern -> code/9 table is the scalar kernel's own (simd/channels/lbp/lbp_patterns.h), held in 16
// registers and looked up by permutes instead of a gather (the AVX2 kernel's gather was most
// of its time): vpermt2ps picks from 32 entries by the pattern's low 5 bits, and bits 5, 6, 7
// choose among the eight results by masked blends. Comparisons are the scalar's (neighbour >=
// centre, false for NaN), so the output is bit-exact.
#include "simd/lanes/fp_contract_off_avx2.h"  // first: the same rule as the AVX2 files (see there)

#include "simd/channels/table/channel_kernels_avx512.h"
#include "simd/lanes/intrinsics_avx512.h"
#include "simd/channels/lbp/lbp_patterns.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::avx512 {
namespace {

constexpr int kLanes = 16;

// The 256 table values as 16 vectors of 16, resident in registers across a plane.
struct PatternRegisters {
  __m512 part[kLbpPatterns / kLanes];
  explicit PatternRegisters(const float* values) {
    for (int i = 0; i < kLbpPatterns / kLanes; ++i) part[i] = _mm512_loadu_ps(values + i * kLanes);
  }
  // table[pattern] per lane, pattern in [0, 256).
  __m512 lookup(__m512i pattern) const {
    __m512 by_low5[8];
    for (int i = 0; i < 8; ++i) by_low5[i] = _mm512_permutex2var_ps(part[2 * i], pattern, part[2 * i + 1]);
    const __mmask16 bit5 = _mm512_test_epi32_mask(pattern, _mm512_set1_epi32(1 << 5));
    const __mmask16 bit6 = _mm512_test_epi32_mask(pattern, _mm512_set1_epi32(1 << 6));
    const __mmask16 bit7 = _mm512_test_epi32_mask(pattern, _mm512_set1_epi32(1 << 7));
    __m512 by_low6[4], by_low7[2];
    for (int i = 0; i < 4; ++i) by_low6[i] = _mm512_mask_blend_ps(bit5, by_low5[2 * i], by_low5[2 * i + 1]);
    for (int i = 0; i < 2; ++i) by_low7[i] = _mm512_mask_blend_ps(bit6, by_low6[2 * i], by_low6[2 * i + 1]);
    return _mm512_mask_blend_ps(bit7, by_low7[0], by_low7[1]);
  }
};

// Pattern of the 16 pixels at x: bit p set where neighbour p >= the centre.
inline __m512i patterns(const float* up, const float* mid, const float* down, int x) {
  const __m512 c = _mm512_loadu_ps(mid + x);
  const float* neighbour[8] = {mid + x + 1,  up + x + 1,   up + x,   up + x - 1,
                               mid + x - 1,  down + x - 1, down + x, down + x + 1};
  __m512i pattern = _mm512_setzero_si512();
  for (int p = 0; p < 8; ++p) {
    const __mmask16 set = _mm512_cmp_ps_mask(_mm512_loadu_ps(neighbour[p]), c, _CMP_GE_OQ);
    pattern = _mm512_mask_or_epi32(pattern, set, pattern, _mm512_set1_epi32(1 << p));
  }
  return pattern;
}

}  // namespace

void lbp(const float* gray, std::ptrdiff_t src_stride, int width, int height, float* dst,
         std::ptrdiff_t dst_stride) {
  const PatternRegisters table(lbp_pattern_values());
  for (int y = 0; y < height; ++y) {
    const float* mid = gray + y * src_stride;
    const float* up = y > 0 ? mid - src_stride : mid;
    const float* down = y < height - 1 ? mid + src_stride : mid;
    float* out = dst + y * dst_stride;
    int x = 0;
    if (width >= kLanes + 2) {
      scalar::lbp_span(gray, src_stride, width, height, y, 0, 1, out);
      // Interior pixels [1, width - 1) in vectors of 16; the last vector is moved back to
      // end at width - 1 (recomputing up to 15 pixels, identically): only the border is scalar.
      const int last = width - 1 - kLanes;
      for (x = 1; x <= last + kLanes - 1; x += kLanes) {
        if (x > last) x = last;
        _mm512_storeu_ps(out + x, table.lookup(patterns(up, mid, down, x)));
      }
      x = width - 1;
    }
    scalar::lbp_span(gray, src_stride, width, height, y, x, width, out);
  }
}

}  // namespace ubd::avx512
