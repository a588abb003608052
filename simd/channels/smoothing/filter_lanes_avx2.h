// The AVX2 lane arithmetic the triangle filters share: simd/channels/smoothing/conv_tri_vector.h (conv_tri_avx2.cpp)
// and the fused level pass, simd/resample/resample_smooth_vector.h (simd/resample/resample_smooth_avx2.cpp) both bind
// it, so that the two filters round every sum the same way. Internal linkage: only AVX2-flagged
// files include it (after simd/lanes/fp_contract_off.h).
#pragma once

#include <immintrin.h>

#include "simd/lanes/lanes_avx2.h"

namespace ubd::avx2 {
namespace {

struct FilterLanes : Lanes {
  // a + 2b in one fused multiply-add: 2b is exact (a power-of-two scaling), so rounding
  // a + 2b once is what the separate multiply and add give (unless 2b overflows, |b| >= 2^127).
  static V add_twice(V a, V b) { return _mm256_fmadd_ps(_mm256_set1_ps(2.0f), b, a); }
  template <int K>
  static V shift(V a, V b) {                                                      // lanes K .. K + 7 of a:b, 0 < K < 8
    const __m256i mid = _mm256_castps_si256(_mm256_permute2f128_ps(a, b, 0x21));  // lanes 4 .. 11
    if constexpr (K == 4) return _mm256_castsi256_ps(mid);
    if constexpr (K < 4) return _mm256_castsi256_ps(_mm256_alignr_epi8(mid, _mm256_castps_si256(a), 4 * K));
    if constexpr (K > 4) return _mm256_castsi256_ps(_mm256_alignr_epi8(_mm256_castps_si256(b), mid, 4 * (K - 4)));
  }
};

}  // namespace
}  // namespace ubd::avx2
