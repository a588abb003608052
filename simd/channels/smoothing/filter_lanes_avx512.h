// The AVX-512 lane arithmetic the triangle filters share: simd/channels/smoothing/conv_tri_vector.h
// (conv_tri_avx512.cpp) and the fused level pass, simd/resample/resample_smooth_vector.h
// (simd/resample/resample_smooth_avx512.cpp) both bind it, so that the two filters round every sum the same way.
// Internal linkage: only AVX-512-flagged files include it (after simd/lanes/fp_contract_off.h).
#pragma once

#include "simd/lanes/intrinsics_avx512.h"
#include "simd/lanes/lanes_avx512.h"

namespace ubd::avx512 {
namespace {

struct FilterLanes : Lanes {
  // a + 2b in one fused multiply-add: 2b is exact (a power-of-two scaling), so rounding
  // a + 2b once is what the separate multiply and add give (unless 2b overflows, |b| >= 2^127).
  static V add_twice(V a, V b) { return _mm512_fmadd_ps(_mm512_set1_ps(2.0f), b, a); }
  template <int K>
  static V shift(V a, V b) {  // lanes K .. K + 15 of a:b, 0 < K < 16
    return _mm512_castsi512_ps(_mm512_alignr_epi32(_mm512_castps_si512(b), _mm512_castps_si512(a), K));
  }
};

}  // namespace
}  // namespace ubd::avx512
