// See simd/resample/resample_plan_avx2.h; the steps of simd/resample/resample_plan_avx512.cpp with 8 lanes:
// the first and last taps of the next 8 outputs give the group's size (the outputs before
// the first one whose window leaves [base, base + 16)), then each slot k is two gathers.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/resample/resample_plan_avx2.h"

#include <immintrin.h>

#include <algorithm>
#include <climits>

#include "simd/lanes/first_lanes_avx2.h"

namespace ubd::avx2 {
namespace {

inline std::uint32_t lane_bits(__m256i mask) {
  return static_cast<std::uint32_t>(_mm256_movemask_ps(_mm256_castsi256_ps(mask)));
}

template <int kSlots>
bool plan_groups(const ResampleAxis& x, ResamplePermutePlan* plan) {
  constexpr int kLanes = 8, kWindow = 16;
  const __m256i zero = _mm256_setzero_si256(), one = _mm256_set1_epi32(1);
  return plan_each_group<kSlots>(x, plan, [&](int d, int used, ResamplePermuteGroup& g) {
    const __m256i valid = first_lanes(x.dst_len - d);
    const __m256i first = _mm256_maskload_epi32(x.begin + d, valid);
    const __m256i end = _mm256_maskload_epi32(x.begin + d + 1, valid);
    const __m256i last = _mm256_sub_epi32(end, one);
    const __m256i lo = _mm256_mask_i32gather_epi32(zero, x.index, first, valid, 4);
    const __m256i hi = _mm256_mask_i32gather_epi32(zero, x.index, last, valid, 4);
    const int base = _mm256_cvtsi256_si32(lo);
    const __m256i vbase = _mm256_set1_epi32(base);
    const __m256i fits = _mm256_and_si256(
        valid, _mm256_andnot_si256(_mm256_cmpgt_epi32(vbase, lo),
                                   _mm256_cmpgt_epi32(_mm256_set1_epi32(kWindow), _mm256_sub_epi32(hi, vbase))));
    const int count = __builtin_ctz(~lane_bits(fits));  // bit 8 is clear: at most 8
    if (count == 0) return 0;                           // output d alone reads more than the window
    const __m256i group = first_lanes(count);
    alignas(32) int his[kLanes];
    _mm256_store_si256(reinterpret_cast<__m256i*>(his), hi);
    int top = INT_MIN;
    for (int k = 0; k < count; ++k) top = std::max(top, his[k]);
    g = permute_group(d, count, base, top - base + 1, kSlots, used);
    const __m256i taps = _mm256_sub_epi32(end, first);
    for (int k = 0; k < kSlots; ++k) {
      const __m256i kk = _mm256_set1_epi32(k);
      const __m256i t = _mm256_min_epi32(_mm256_add_epi32(first, kk), last);
      const __m256i real = _mm256_and_si256(group, _mm256_cmpgt_epi32(taps, kk));
      const __m256i index = _mm256_mask_i32gather_epi32(zero, x.index, t, group, 4);
      const __m256i off = _mm256_andnot_si256(_mm256_cmpeq_epi32(index, _mm256_add_epi32(lo, kk)), real);
      if (lane_bits(off) != 0) return 0;  // not consecutive
      ResamplePermuteTap& tap = plan->tap[used + k];
      _mm256_store_si256(reinterpret_cast<__m256i*>(tap.index),
                         _mm256_and_si256(_mm256_sub_epi32(index, vbase), group));
      _mm256_store_ps(tap.weight,
                      _mm256_mask_i32gather_ps(_mm256_setzero_ps(), x.weight, t, _mm256_castsi256_ps(real), 4));
      g.tap_lanes[k] = lane_bits(real);
    }
    return count;
  });
}

}  // namespace

bool plan_resample_permute(const ResampleAxis& x, ResamplePermutePlan* plan) {
  return plan_by_slot_count(x, plan, [&](auto slots) { return plan_groups<decltype(slots)::value>(x, plan); });
}

}  // namespace ubd::avx2
