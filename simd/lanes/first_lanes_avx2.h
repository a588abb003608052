// All ones in the first n of 8 int32 lanes (n <= 0: none, n >= 8: all), for maskload /
// maskstore and gather masks of the AVX2 resample files. Internal linkage: only AVX2-flagged
// files include it, and none of its copies may be linked into other code.
#pragma once

#include <immintrin.h>

namespace ubd::avx2 {
namespace {

inline __m256i first_lanes(int n) {
  return _mm256_cmpgt_epi32(_mm256_set1_epi32(n), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
}

}  // namespace
}  // namespace ubd::avx2
