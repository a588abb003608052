// The mask of the first n of 16 lanes (n <= 0: none, n >= 16: all), for the AVX-512 resample
// files. Internal linkage: only AVX-512-flagged files include it, and none of its copies may
// be linked into other code.
#pragma once

#include "simd/lanes/intrinsics_avx512.h"

namespace ubd::avx512 {
namespace {

inline __mmask16 first_lanes(int n) { return static_cast<__mmask16>(n >= 16 ? 0xFFFFu : n <= 0 ? 0u : (1u << n) - 1); }

}  // namespace
}  // namespace ubd::avx512
