// AVX-512 level pass (ChannelKernels::resample_smooth): the permute row pass planned once for
// all the level's planes, each plane then resampled and radius-1 smoothed in one sweep
// (simd/resample_smooth_vector.h), 16 lanes. Bit-exact with the composition of
// avx512::resample and avx512::conv_tri, which it runs instead for other radii and for
// axes the permute plan refuses or avx512::resample gives to AVX2 (exact 2:1 shrinks).
//
// Stack: the permute plan and the filter's ring, 49 KB.
#include "simd/avx2/fp_contract_off.h"  // first: the same rule as the AVX2 files (see there)

#include <cstdint>

#include "simd/avx512/channel_kernels_avx512.h"
#include "simd/avx512/first_lanes.h"
#include "simd/avx512/intrinsics.h"
#include "simd/avx512/resample_permute_rows.h"
#include "simd/avx512/resample_plan.h"
#include "simd/resample_smooth_composed.h"
#include "simd/resample_smooth_vector.h"
#include "simd/resample_vector.h"

namespace ubd::avx512 {
namespace {

// The lane policy of simd/resample_smooth_vector.h (the arithmetic as simd/avx512/resample.cpp
// and simd/avx512/conv_tri.cpp bind it).
struct Lanes {
  using V = __m512;
  static constexpr int kLanes = 16;
  static V load(const float* p) { return _mm512_loadu_ps(p); }
  static void store(float* p, V v) { _mm512_storeu_ps(p, v); }
  static V add(V a, V b) { return _mm512_add_ps(a, b); }
  static V mul(V a, V b) { return _mm512_mul_ps(a, b); }
  static V splat(float f) { return _mm512_set1_ps(f); }
  // a + 2b in one fused multiply-add: 2b is exact, so rounding once is what the separate
  // operations give (unless 2b overflows), as in simd/avx512/conv_tri.cpp.
  static V add_twice(V a, V b) { return _mm512_fmadd_ps(_mm512_set1_ps(2.0f), b, a); }
  template <int K>
  static V shift(V a, V b) {  // lanes K .. K + 15 of a:b, 0 < K < 16
    return _mm512_castsi512_ps(_mm512_alignr_epi32(_mm512_castps_si512(b), _mm512_castps_si512(a), K));
  }
  using Index = __m512i;
  static Index indices(const std::int32_t* lanes) { return _mm512_loadu_si512(lanes); }
  static V permute(V v, Index i) { return _mm512_permutexvar_ps(i, v); }
  using Tail = __mmask16;
  static Tail first(int n) { return first_lanes(n); }
  static V load_first(const float* p, Tail m) { return _mm512_maskz_loadu_ps(m, p); }
  static void store_first(float* p, V v, Tail m) { _mm512_mask_storeu_ps(p, m, v); }
};

// The fused planes; false (nothing written) when the axes do not fit the permute plan or
// the fused schedule (resample_smooth_vector::fits). Not inlined, as avx512::resample's
// twin: the plan and the ring leave the stack before a fallback runs.
__attribute__((noinline)) bool permute_planes(const float* const* src, std::ptrdiff_t src_stride, float* const* dst,
                                              std::ptrdiff_t dst_stride, int planes, const ResampleAxis& x,
                                              const ResampleAxis& y, const float* ratio, float* resample_scratch) {
  ResamplePermutePlan plan;
  if (!resample_smooth_vector::fits(x, y) || !plan_resample_permute(x, &plan)) return false;
  const int mid_w = x.dst_len, rows = y.src_len;
  for (int p = 0; p < planes; ++p) {
    const float* in = src[p];
    resample_smooth_vector::plane<Lanes>(x, y, ratio[p], dst[p], dst_stride, resample_scratch,
                                         [&](int done, int need) {
                                           const int count = std::min(std::max(need - done, kRowBatch), rows - done);
                                           permute_rows(in + done * src_stride, src_stride, count, plan,
                                                        resample_scratch + static_cast<std::ptrdiff_t>(done) * mid_w,
                                                        mid_w);
                                           return done + count;
                                         });
  }
  return true;
}

}  // namespace

void resample_smooth(const float* const* src, std::ptrdiff_t src_stride, float* const* dst, std::ptrdiff_t dst_stride,
                     int planes, const ResampleAxis& x, const ResampleAxis& y, const float* ratio, int radius,
                     float* resample_scratch, float* smooth_scratch) {
  if (radius != 1 || resample_vector::has_no_output(x, y) || resample_vector::is_exact_halving(x) ||
      !permute_planes(src, src_stride, dst, dst_stride, planes, x, y, ratio, resample_scratch))
    resample_smooth_composed<resample, conv_tri>(src, src_stride, dst, dst_stride, planes, x, y, ratio, radius,
                                                 resample_scratch, smooth_scratch);
}

}  // namespace ubd::avx512
