// AVX-512 separable resampling, bit-exact with simd/resample/resample_scalar.cpp (see there for the
// operations): the fused schedule of simd/resample/resample_vector.h with a row pass of in-register
// permutes instead of transposes (simd/resample/resample_permute_plan.h, planned by
// simd/resample/resample_plan_avx512.h), 16 outputs per vector, and the column pass 16 columns per vector.
//
// Exact 2:1 shrinks in both axes take the in-register halving (simd/resample/resample_half_avx512.h;
// through the permutes they measured slower: BM_ResampleHalf 0.043 ms against 0.031 for the
// AVX2 even/odd split, 0.023 for the halving). Axes the permute plan does not take (outputs
// without taps or with more than kPermuteMaxTaps, i.e. shrinks below about 1/3, taps out of
// order, more groups or tap positions than a plan holds) and the other exact 2:1 shrinks take
// the AVX2 kernel.
// On BM_ResampleLevels (the pyramid's approximated levels) this kernel takes about 2/3 of
// the AVX2 one's time: plan 0.03 ms, row pass 0.12, column pass 0.09 of 0.28.
//
// Stack: the plan, 36 KB; on a fallback, the AVX2 kernel's (at most about 50 KB) instead.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/table/channel_kernels_named.h"
#include "simd/lanes/intrinsics_avx512.h"
#include "simd/resample/resample_half_avx512.h"
#include "simd/resample/resample_permute_passes.h"
#include "simd/resample/resample_permute_rows_avx512.h"
#include "simd/resample/resample_plan_avx512.h"
#include "simd/resample/resample_vector.h"
#include "simd/lanes/lanes_avx512.h"

namespace ubd::avx512 {
namespace {

// The permute schedule (simd/resample/resample_permute_passes.h); false when x does not fit its plan.
constexpr auto permute_resample =
    resample_permute_passes::resample<Lanes, plan_resample_permute, permute_rows, kRowBatch>;

}  // namespace

void resample(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, const ResampleAxis& x,
              const ResampleAxis& y, float ratio, float* scratch) {
  // Both axes exact 2:1 (and no overlap): resample_half_avx512.cpp; exact 2:1 in x alone: AVX2, below.
  if (resample_vector::has_no_output(x, y) || resample_half(src, src_stride, dst, dst_stride, x, y, ratio)) return;
  if (resample_vector::is_exact_halving(x) || !permute_resample(src, src_stride, dst, dst_stride, x, y, ratio, scratch))
    avx2::resample(src, src_stride, dst, dst_stride, x, y, ratio, scratch);
}

}  // namespace ubd::avx512
