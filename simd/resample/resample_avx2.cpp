// AVX2 separable resampling: the schedule of simd/resample/resample_vector.h, 8 lanes, bit-exact with
// simd/resample/resample_scalar.cpp (see there for the operations). Axes the permute plan takes
// (simd/resample/resample_permute_plan.h: scales of about 1/2 and up, planned by
// simd/resample/resample_plan_avx2.h) get its row pass of in-register permutes, as AVX-512 does with
// 16 lanes; exact 2:1 shrinks and the rest the transposed row pass of resample_rows.h. On
// BM_ResampleLevels the permutes measured 0.383 ms against 0.415 for the transposes alone
// (the planner's 0.04 ms included: here a tap costs two permutes and a blend, not one).
//
// Stack: the permute plan (36 KB) or the transposed pass' plan and window (about 50 KB), never
// both (each schedule runs in a function of its own).
//
// AVX2 level pass (ChannelKernels::resample_smooth): the permute row pass planned once for
// all the level's planes, each plane then resampled and radius-1 smoothed in one sweep
// (simd/resample/resample_smooth_vector.h), 8 lanes. Bit-exact with the composition of avx2::resample
// and avx2::conv_tri, which it runs instead for what resample_smooth_fused() refuses: other
// radii, x exact 2:1 shrinks (avx2::resample's transposed row pass), axes the permute plan
// refuses (more than 4 taps per output, an output reading more than its 16-sample window, or
// more than its 96 groups of at most 8 outputs: any row over 768 outputs), rows over 1024
// outputs, outputs of more than 64 column taps, overlap.
//
// Stack of the level pass: the permute plan and the filter's ring, 49 KB.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include <immintrin.h>

#include "simd/channels/table/channel_kernels_named.h"
#include "simd/resample/resample_permute_passes.h"
#include "simd/resample/resample_smooth_fused.h"
#include "simd/resample/resample_permute_rows_avx2.h"
#include "simd/resample/resample_plan_avx2.h"
#include "simd/resample/resample_vector.h"
#include "simd/lanes/lanes_avx2.h"

namespace ubd::avx2 {
namespace {

struct ResampleLanes : Lanes {
  // Loading, the 8 x 8 transpose does its 128-bit half in the loads (two-register loads
  // of 4 samples), leaving 16 in-lane shuffles instead of 24. Storing, it keeps whole-vector
  // stores: the column pass soon loads each scratch vector, and a load that spans two
  // recent stores is not forwarded from them (it waits until they are written). (Pairs of
  // 128-bit stores without the last 8 shuffles measured the same on BM_ResampleLevels.)
  static void load_transposed(const float* const (&rows)[8], int j, V (&v)[8]) {
    V a[4], b[4];  // a[k]: samples j .. j+3 of rows k (low half) and k+4 (high); b: j+4 .. j+7
    for (int k = 0; k < 4; ++k) {
      a[k] = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(rows[k] + j)), _mm_loadu_ps(rows[k + 4] + j), 1);
      b[k] = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(rows[k] + j + 4)),
                                  _mm_loadu_ps(rows[k + 4] + j + 4), 1);
    }
    Lanes::transpose_halves(a, v);
    Lanes::transpose_halves(b, v + 4);
  }
  static void store_transposed(V (&v)[8], float* const (&rows)[8], int j) {
    V lo[4], hi[4];  // lo[k]: outputs j .. j+3 of rows k (low half) and k+4 (high); hi: j+4 .. j+7
    Lanes::transpose_halves(v, lo);
    Lanes::transpose_halves(v + 4, hi);
    for (int k = 0; k < 4; ++k) {
      _mm256_storeu_ps(rows[k] + j, _mm256_permute2f128_ps(lo[k], hi[k], 0x20));
      _mm256_storeu_ps(rows[k + 4] + j, _mm256_permute2f128_ps(lo[k], hi[k], 0x31));
    }
  }
  // The in-lane shuffles leave the outputs in the order 0 1 4 5 2 3 6 7; one cross-lane
  // permute of the sum (rather than of both halves) puts them back.
  static V halve(const float* p, V w0, V w1) {
    const V a = _mm256_loadu_ps(p), b = _mm256_loadu_ps(p + 8);
    const V even = _mm256_shuffle_ps(a, b, _MM_SHUFFLE(2, 0, 2, 0));
    const V odd = _mm256_shuffle_ps(a, b, _MM_SHUFFLE(3, 1, 3, 1));
    const V sum = _mm256_add_ps(_mm256_mul_ps(even, w0), _mm256_mul_ps(odd, w1));
    return _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(sum), _MM_SHUFFLE(3, 1, 2, 0)));
  }
};

// The permute schedule (simd/resample/resample_permute_passes.h); false when x does not fit its plan.
constexpr auto permute_resample =
    resample_permute_passes::resample<ResampleLanes, plan_resample_permute, permute_rows, kRowBatch>;

// The transposed schedule, out of line as well: whatever a compiler inlines (clang inlined it
// into resample(), whose frame then held its 50 KB under the permute pass' 36 KB), at most
// one of the two plans is on the stack.
__attribute__((noinline)) void transposed_resample(const float* src, std::ptrdiff_t src_stride, float* dst,
                                                   std::ptrdiff_t dst_stride, const ResampleAxis& x,
                                                   const ResampleAxis& y, float ratio, float* scratch) {
  resample_vector::resample<ResampleLanes>(src, src_stride, dst, dst_stride, x, y, ratio, scratch);
}

}  // namespace

void resample(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, const ResampleAxis& x,
              const ResampleAxis& y, float ratio, float* scratch) {
  if (resample_vector::has_no_output(x, y)) return;
  if (resample_vector::is_exact_halving(x) || !permute_resample(src, src_stride, dst, dst_stride, x, y, ratio, scratch))
    transposed_resample(src, src_stride, dst, dst_stride, x, y, ratio, scratch);
}

// The fused level pass (simd/resample/resample_permute_passes.h).
bool resample_smooth_fused(const float* const* src, std::ptrdiff_t src_stride, float* const* dst,
                           std::ptrdiff_t dst_stride, int planes, const ResampleAxis& x, const ResampleAxis& y,
                           const float* ratio, int radius, float* resample_scratch) {
  return resample_permute_passes::resample_smooth<Lanes, plan_resample_permute, permute_rows, kRowBatch>(
      src, src_stride, dst, dst_stride, planes, x, y, ratio, radius, resample_scratch);
}

}  // namespace ubd::avx2
