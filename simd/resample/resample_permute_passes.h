// The permute schedules of the AVX2 and AVX-512 files, written once: the row pass of in-register
// permutes (simd/resample/resample_permute_rows_<isa>.h) under a plan made once per call
// (simd/resample/resample_plan_<isa>.h), in batches of kRowBatch input rows, feeding the
// column pass of resample_vector::fused_passes (resample) or
// resample_smooth_vector::resample_smooth_planes (the fused level pass). Both return false,
// writing nothing, when x does not fit the plan.
//
// Not inlined: the plan (36 KB) and the fused pass' ring leave the stack before a fallback
// (another schedule, or the composition) puts its own frame on it.
#pragma once

#include <cstddef>

#include "simd/channel_kernels.h"
#include "simd/resample/resample_permute_plan.h"
#include "simd/resample/resample_smooth_vector.h"
#include "simd/resample/resample_vector.h"

namespace ubd::resample_permute_passes {
namespace {  // internal linkage, see simd/resample/resample_lanes.h

using Planner = bool(const ResampleAxis& x, ResamplePermutePlan* plan);
// Input rows [0, rows) of `in` (src_len samples each) -> their outputs, rows of `out` mid_w apart.
using RowPass = void(const float* in, std::ptrdiff_t in_stride, int src_len, int rows, const ResamplePermutePlan& plan,
                     float* out, int mid_w);

template <class L, Planner* kPlan, RowPass* kRows, int kRowBatch>
[[gnu::noinline]] bool resample(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride,
                                const ResampleAxis& x, const ResampleAxis& y, float ratio, float* scratch) {
  ResamplePermutePlan plan;
  if (!kPlan(x, &plan)) return false;
  const int src_len = x.src_len, mid_w = x.dst_len, rows = y.src_len;
  resample_vector::fused_passes<L>(src, src_stride, dst, dst_stride, x, y, ratio, scratch, [&](int done, int need) {
    const int count = permute_rows_next(done, need, rows, kRowBatch);
    kRows(src + done * src_stride, src_stride, src_len, count, plan,
          scratch + static_cast<std::ptrdiff_t>(done) * mid_w, mid_w);
    return done + count;
  });
  return true;
}

// The planes of one level, under one plan for all of them (simd/resample/resample_smooth_fused.h);
// false also for what resample_smooth_vector::may_fuse() refuses.
template <class L, Planner* kPlan, RowPass* kRows, int kRowBatch>
[[gnu::noinline]] bool resample_smooth_planned(const float* const* src, std::ptrdiff_t src_stride, float* const* dst,
                                               std::ptrdiff_t dst_stride, int planes, const ResampleAxis& x,
                                               const ResampleAxis& y, const float* ratio, float* resample_scratch) {
  ResamplePermutePlan plan;
  if (!kPlan(x, &plan)) return false;
  const int src_len = x.src_len, mid_w = x.dst_len;  // by value: read through x, the pass was 4% slower (BM_LevelPass)
  resample_smooth_vector::resample_smooth_planes<L>(
      src, src_stride, dst, dst_stride, planes, x, y, ratio, resample_scratch, kRowBatch,
      [&plan, src_stride, src_len, mid_w](const float* in, int count, float* out) {
        kRows(in, src_stride, src_len, count, plan, out, mid_w);
      });
  return true;
}
template <class L, Planner* kPlan, RowPass* kRows, int kRowBatch>
bool resample_smooth(const float* const* src, std::ptrdiff_t src_stride, float* const* dst, std::ptrdiff_t dst_stride,
                     int planes, const ResampleAxis& x, const ResampleAxis& y, const float* ratio, int radius,
                     float* resample_scratch) {
  return resample_smooth_vector::may_fuse(src, src_stride, dst, dst_stride, planes, x, y, radius) &&
         resample_smooth_planned<L, kPlan, kRows, kRowBatch>(src, src_stride, dst, dst_stride, planes, x, y, ratio,
                                                             resample_scratch);
}

}  // namespace
}  // namespace ubd::resample_permute_passes
