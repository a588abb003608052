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
// Stack: the permute plan and the filter's ring, 49 KB.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include <cstdint>

#include "simd/channels/table/channel_kernels_named.h"
#include "simd/channels/smoothing/filter_lanes_avx512.h"
#include "simd/lanes/first_lanes_avx512.h"
#include "simd/lanes/intrinsics_avx512.h"
#include "simd/resample/resample_permute_rows_avx512.h"
#include "simd/resample/resample_plan_avx512.h"
#include "simd/resample/resample_smooth_fused_avx512.h"
#include "simd/resample/resample_smooth_composed.h"
#include "simd/resample/resample_smooth_vector.h"
#include "simd/resample/resample_vector.h"

namespace ubd::avx512 {
namespace {

// The lane policy of simd/resample/resample_smooth_vector.h: the filters' shared arithmetic
// (simd/channels/smoothing/filter_lanes_avx512.h), plus the permutes and masked tails of the fused pass.
struct SmoothLanes : FilterLanes {
  using Index = __m512i;
  static Index indices(const std::int32_t* lanes) { return _mm512_loadu_si512(lanes); }
  static V permute(V v, Index i) { return _mm512_permutexvar_ps(i, v); }
  using Tail = __mmask16;
  static Tail first(int n) { return first_lanes(n); }
  static V load_first(const float* p, Tail m) { return _mm512_maskz_loadu_ps(m, p); }
  static void store_first(float* p, V v, Tail m) { _mm512_mask_storeu_ps(p, m, v); }
};

// The fused planes under a permute plan made here, once for all of them; false (nothing
// written) when x does not fit the plan. Not inlined, as avx512::resample's twin: the plan
// and the ring leave the stack before a fallback runs.
__attribute__((noinline)) bool fused_planes(const float* const* src, std::ptrdiff_t src_stride, float* const* dst,
                                            std::ptrdiff_t dst_stride, int planes, const ResampleAxis& x,
                                            const ResampleAxis& y, const float* ratio, float* resample_scratch) {
  ResamplePermutePlan plan;
  if (!plan_resample_permute(x, &plan)) return false;
  const int mid_w = x.dst_len;  // by value: read through x, the pass was 4% slower (BM_LevelPass)
  resample_smooth_vector::resample_smooth_planes<SmoothLanes>(
      src, src_stride, dst, dst_stride, planes, x, y, ratio, resample_scratch, kRowBatch,
      [&plan, src_stride, mid_w](const float* in, int count, float* out) {
        permute_rows(in, src_stride, count, plan, out, mid_w);
      });
  return true;
}

}  // namespace

bool resample_smooth_fused(const float* const* src, std::ptrdiff_t src_stride, float* const* dst,
                           std::ptrdiff_t dst_stride, int planes, const ResampleAxis& x, const ResampleAxis& y,
                           const float* ratio, int radius, float* resample_scratch) {
  if (radius != 1 || resample_vector::has_no_output(x, y) || resample_vector::is_exact_halving(x) ||
      !resample_smooth_vector::fits(x, y) ||
      resample_smooth_vector::dst_overlaps_src(src, src_stride, dst, dst_stride, planes, x, y))
    return false;
  return fused_planes(src, src_stride, dst, dst_stride, planes, x, y, ratio, resample_scratch);
}

void resample_smooth(const float* const* src, std::ptrdiff_t src_stride, float* const* dst, std::ptrdiff_t dst_stride,
                     int planes, const ResampleAxis& x, const ResampleAxis& y, const float* ratio, int radius,
                     float* resample_scratch, float* smooth_scratch) {
  if (!resample_smooth_fused(src, src_stride, dst, dst_stride, planes, x, y, ratio, radius, resample_scratch))
    resample_smooth_composed<resample, conv_tri>(src, src_stride, dst, dst_stride, planes, x, y, ratio, radius,
                                                 resample_scratch, smooth_scratch);
}

}  // namespace ubd::avx512
