// The AVX-512 LBP: simd/channels/lbp/lbp_vector.h bound to the AVX-512 lanes, 16 pixels at a
// time. The 256 pattern values are held in 16 registers and looked up by permutes instead of
// a gather (the AVX2 kernel's gather was most of its time): vpermt2ps picks from 32 entries
// by the pattern's low 5 bits, and bits 5, 6, 7 choose among the eight results by masked
// blends.
#include "simd/lanes/fp_contract_off_avx2.h"  // first: the same rule as the AVX2 files (see there)

#include "simd/channels/lbp/lbp_vector.h"
#include "simd/channels/table/channel_kernels_avx512.h"
#include "simd/lanes/lanes_avx512.h"

namespace ubd::avx512 {
namespace {

// The 256 table values as 16 vectors of 16, resident in registers across a plane.
struct PatternRegisters {
  __m512 part[kLbpPatterns / Lanes::kLanes];
  explicit PatternRegisters(const float* values) {
    for (int i = 0; i < kLbpPatterns / Lanes::kLanes; ++i) part[i] = _mm512_loadu_ps(values + i * Lanes::kLanes);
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

}  // namespace

void lbp(const float* gray, std::ptrdiff_t src_stride, int width, int height, float* dst,
         std::ptrdiff_t dst_stride) {
  lbp_vector::lbp<Lanes, PatternRegisters>(gray, src_stride, width, height, dst, dst_stride);
}

}  // namespace ubd::avx512
