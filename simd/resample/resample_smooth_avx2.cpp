// AVX2 level pass (ChannelKernels::resample_smooth): the permute row pass planned once for
// all the level's planes, each plane then resampled and radius-1 smoothed in one sweep
// (simd/resample/resample_smooth_vector.h), 8 lanes. Bit-exact with the composition of avx2::resample
// and avx2::conv_tri, which it runs instead for what resample_smooth_fused() refuses: other
// radii, x exact 2:1 shrinks (avx2::resample's transposed row pass), axes the permute plan
// refuses (more than 4 taps per output, an output reading more than its 16-sample window, or
// more than its 96 groups of at most 8 outputs: any row over 768 outputs), rows over 1024
// outputs, outputs of more than 64 column taps, overlap.
//
// Stack: the permute plan and the filter's ring, 49 KB.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include <immintrin.h>

#include <cstdint>

#include "simd/lanes/lanes_avx2.h"
#include "simd/lanes/first_lanes_avx2.h"
#include "simd/resample/resample_permute_rows_avx2.h"
#include "simd/resample/resample_plan_avx2.h"
#include "simd/resample/resample_permute_passes.h"
#include "simd/resample/resample_smooth_fused.h"
#include "simd/resample/resample_smooth_vector.h"
#include "simd/resample/resample_vector.h"

namespace ubd::avx2 {
namespace {

// The lane policy of simd/resample/resample_smooth_vector.h: the filters' shared arithmetic
// (simd/lanes/lanes_avx2.h), plus the permutes and masked tails of the fused pass.
struct SmoothLanes : Lanes {
  using Index = __m256i;
  static Index indices(const std::int32_t* lanes) {
    return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(lanes));
  }
  static V permute(V v, Index i) { return _mm256_permutevar8x32_ps(v, i); }
  using Tail = __m256i;
  static Tail first(int n) { return first_lanes(n); }
  static V load_first(const float* p, Tail m) { return _mm256_maskload_ps(p, m); }
  static void store_first(float* p, V v, Tail m) { _mm256_maskstore_ps(p, m, v); }
};

}  // namespace

bool resample_smooth_fused(const float* const* src, std::ptrdiff_t src_stride, float* const* dst,
                           std::ptrdiff_t dst_stride, int planes, const ResampleAxis& x, const ResampleAxis& y,
                           const float* ratio, int radius, float* resample_scratch) {
  return resample_smooth_vector::may_fuse(src, src_stride, dst, dst_stride, planes, x, y, radius) &&
         resample_permute_passes::resample_smooth<SmoothLanes, plan_resample_permute, permute_rows, kRowBatch>(
             src, src_stride, dst, dst_stride, planes, x, y, ratio, resample_scratch);
}

}  // namespace ubd::avx2
