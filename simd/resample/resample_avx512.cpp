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
//
// AVX-512 level pass (ChannelKernels::resample_smooth): the permute row pass planned once for
// all the level's planes, each plane then resampled and radius-1 smoothed in one sweep
// (simd/resample/resample_smooth_vector.h), 16 lanes. Bit-exact with the composition of
// avx512::resample and avx512::conv_tri, which it runs instead for what
// resample_smooth_fused() refuses: other radii, x an exact 2:1 shrink (avx512::resample halves
// both axes itself or hands x-only halving to AVX2), axes the permute plan refuses (more
// than 4 taps per output, an output reading more than its 32-sample window, or more than its
// 96 groups of at most 16 outputs), rows over 1024 outputs, outputs of more than 64 column
// taps, overlap.
//
// Stack of the level pass: the permute plan and the filter's ring, 49 KB.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/table/channel_kernels_named.h"
#include "simd/lanes/intrinsics_avx512.h"
#include "simd/resample/resample_half_avx512.h"
#include "simd/resample/resample_permute_passes.h"
#include "simd/resample/resample_smooth_fused.h"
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

// The fused level pass (simd/resample/resample_permute_passes.h).
bool resample_smooth_fused(const float* const* src, std::ptrdiff_t src_stride, float* const* dst,
                           std::ptrdiff_t dst_stride, int planes, const ResampleAxis& x, const ResampleAxis& y,
                           const float* ratio, int radius, float* resample_scratch) {
  return resample_permute_passes::resample_smooth<Lanes, plan_resample_permute, permute_rows, kRowBatch>(
      src, src_stride, dst, dst_stride, planes, x, y, ratio, radius, resample_scratch);
}

}  // namespace ubd::avx512
