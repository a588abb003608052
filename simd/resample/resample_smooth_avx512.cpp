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

#include "simd/lanes/lanes_avx512.h"
#include "simd/lanes/first_lanes_avx512.h"
#include "simd/lanes/intrinsics_avx512.h"
#include "simd/resample/resample_permute_rows_avx512.h"
#include "simd/resample/resample_plan_avx512.h"
#include "simd/resample/resample_permute_passes.h"
#include "simd/resample/resample_smooth_fused.h"
#include "simd/resample/resample_smooth_vector.h"
#include "simd/resample/resample_vector.h"

namespace ubd::avx512 {
namespace {

// The lane policy of simd/resample/resample_smooth_vector.h: the filters' shared arithmetic
// (simd/lanes/lanes_avx512.h), plus the permutes and masked tails of the fused pass.
struct SmoothLanes : Lanes {
  using Index = __m512i;
  static Index indices(const std::int32_t* lanes) { return _mm512_loadu_si512(lanes); }
  static V permute(V v, Index i) { return _mm512_permutexvar_ps(i, v); }
  using Tail = __mmask16;
  static Tail first(int n) { return first_lanes(n); }
  static V load_first(const float* p, Tail m) { return _mm512_maskz_loadu_ps(m, p); }
  static void store_first(float* p, V v, Tail m) { _mm512_mask_storeu_ps(p, m, v); }
};

}  // namespace

bool resample_smooth_fused(const float* const* src, std::ptrdiff_t src_stride, float* const* dst,
                           std::ptrdiff_t dst_stride, int planes, const ResampleAxis& x, const ResampleAxis& y,
                           const float* ratio, int radius, float* resample_scratch) {
  return resample_smooth_vector::may_fuse(src, src_stride, dst, dst_stride, planes, x, y, radius) &&
         resample_permute_passes::resample_smooth<SmoothLanes, plan_resample_permute, permute_rows, kRowBatch>(
             src, src_stride, dst, dst_stride, planes, x, y, ratio, resample_scratch);
}

}  // namespace ubd::avx512
