// See simd/resample/resample_plan_avx512.h. Per group: the first and last taps of the next 16
// outputs (two loads of x.begin, two gathers of x.index) give the group's size at once -- the
// outputs before the first one whose window leaves [base, base + 32), base being the first
// output's first tap -- then each slot k is two gathers (index and weight of tap
// min(k, n - 1)), as the scalar planner fills it.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/resample/resample_plan_avx512.h"

#include <cstdint>

#include "simd/lanes/first_lanes_avx512.h"
#include "simd/lanes/intrinsics_avx512.h"

namespace ubd::avx512 {
namespace {

template <int kSlots>
bool plan_groups(const ResampleAxis& x, ResamplePermutePlan* plan) {
  constexpr int kWindow = 32;
  const __m512i zero = _mm512_setzero_si512(), one = _mm512_set1_epi32(1);
  return plan_each_group<kSlots>(x, plan, [&](int d, int used, ResamplePermuteGroup& g) {
    const __mmask16 valid = first_lanes(x.dst_len - d);
    const __m512i first = _mm512_maskz_loadu_epi32(valid, x.begin + d);
    const __m512i end = _mm512_maskz_loadu_epi32(valid, x.begin + d + 1);
    const __m512i last = _mm512_sub_epi32(end, one);
    const __m512i lo = _mm512_mask_i32gather_epi32(zero, valid, first, x.index, 4);
    const __m512i hi = _mm512_mask_i32gather_epi32(zero, valid, last, x.index, 4);
    const int base = _mm_cvtsi128_si32(_mm512_castsi512_si128(lo));
    const __mmask16 fits = _mm512_mask_cmpge_epi32_mask(valid, lo, _mm512_set1_epi32(base)) &
                           _mm512_cmplt_epi32_mask(_mm512_sub_epi32(hi, _mm512_set1_epi32(base)),
                                                   _mm512_set1_epi32(kWindow));
    const int count = __builtin_ctz(~static_cast<std::uint32_t>(fits));  // bit 16 is clear: at most 16
    if (count == 0) return 0;                                            // output d alone reads more than the window
    const __mmask16 group = first_lanes(count);
    g = permute_group(d, count, base, _mm512_mask_reduce_max_epi32(group, hi) - base + 1, kSlots, used);
    const __m512i taps = _mm512_sub_epi32(end, first);
    for (int k = 0; k < kSlots; ++k) {
      const __m512i kk = _mm512_set1_epi32(k);
      const __m512i t = _mm512_min_epi32(_mm512_add_epi32(first, kk), last);
      const __mmask16 real = _mm512_mask_cmpgt_epi32_mask(group, taps, kk);
      const __m512i index = _mm512_mask_i32gather_epi32(zero, group, t, x.index, 4);
      if (_mm512_mask_cmpneq_epi32_mask(real, index, _mm512_add_epi32(lo, kk)) != 0) return 0;  // not consecutive
      ResamplePermuteTap& tap = plan->tap[used + k];
      _mm512_store_si512(tap.index, _mm512_maskz_sub_epi32(group, index, _mm512_set1_epi32(base)));
      _mm512_store_ps(tap.weight, _mm512_mask_i32gather_ps(_mm512_setzero_ps(), real, t, x.weight, 4));
      g.tap_lanes[k] = real;
    }
    return count;
  });
}

}  // namespace

bool plan_resample_permute(const ResampleAxis& x, ResamplePermutePlan* plan) {
  return plan_by_slot_count(x, plan, [&](auto slots) { return plan_groups<decltype(slots)::value>(x, plan); });
}

}  // namespace ubd::avx512
