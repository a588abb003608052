// Separable resampling for the vector ISAs: one schedule, instantiated by the SSE4.1, AVX2,
// AVX-512 and NEON resample.cpp files with their lane type. Include it after the ISA's
// fp_contract_off.h (no FMA contraction), and only from those files.
//
// Bit-exact with simd/resample/resample_scalar.cpp (the specification): the same two passes, row
// pass into scratch (x), column pass out of it (y, weights times ratio), and per output the
// first tap a plain product and further taps added in index order. Only the schedule
// differs: the passes are fused. Output rows are emitted in order, each as soon as the
// input rows its taps read are row-resampled, so a scratch row is read back while it is
// still in cache (the plane-sized intermediate made two round trips through memory). The
// scratch layout is the scalar kernel's (input row r at r * x.dst_len, resample_scratch_floats()).
// When dst overlaps src (the scalar kernel reads every input row before writing any
// output), the row pass runs to the end first.
//
// Stack: the row plan (a 32 KB tap table) and one transposed window (8 KB for 4 lanes,
// 16 KB for 8), about 50 KB per call.
//
// Files: resample_lanes.h (lane policy, scalar loops), resample_rows.h (row pass and its
// per-call plan), resample_columns.h (column pass); this one drives them. AVX-512 and AVX2
// drive the same column pass with a row pass of permutes where their plan takes the axis
// (simd/resample/resample_permute_plan.h, simd/resample/resample_permute_rows_avx2.h and its AVX-512 twin),
// and so does the fused level pass (simd/resample/resample_smooth_vector.h) without the column pass.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "simd/channel_kernels.h"
#include "simd/resample/resample_axis_checks.h"
#include "simd/resample/resample_columns.h"
#include "simd/resample/resample_rows.h"

namespace ubd::resample_vector {
namespace {  // internal linkage, see resample_lanes.h

// The fused passes: output rows in order, each once advance_rows(done, need) -- which row
// resamples input rows from `done` until at least `need` are in scratch and returns the new
// count done -- has made its taps' rows ready. A row pass other than RowPass<L> (the
// permute ones of AVX-512 and AVX2) plugs in here.
template <class L, class AdvanceRows>
void fused_passes(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride,
                  const ResampleAxis& x, const ResampleAxis& y, float ratio, float* scratch,
                  AdvanceRows&& advance_rows) {
  const int mid_w = x.dst_len, rows = y.src_len;
  const bool in_place = overlaps(src, plane_floats(src_stride, x.src_len, rows), dst,
                                 plane_floats(dst_stride, mid_w, y.dst_len));
  int done = in_place ? advance_rows(0, rows) : 0;
  for (int d = 0; d < y.dst_len; ++d) {
    int need = 0;
    for (int t = y.begin[d]; t < y.begin[d + 1]; ++t) need = std::max(need, y.index[t] + 1);
    if (need > done) done = advance_rows(done, need);
    ColumnPass<L>::row(scratch, mid_w, y, d, ratio, dst + d * dst_stride);
  }
}

template <class L>
void resample(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, const ResampleAxis& x,
              const ResampleAxis& y, float ratio, float* scratch) {
  if (has_no_output(x, y)) return;
  RowPlan plan;
  plan_rows(x, L::kLanes, &plan);
  typename RowPass<L>::Window window;
  const int rows = y.src_len;
  fused_passes<L>(src, src_stride, dst, dst_stride, x, y, ratio, scratch, [&](int done, int need) {
    return RowPass<L>::advance(src, src_stride, x, plan, rows, done, need, window, scratch);
  });
}

}  // namespace
}  // namespace ubd::resample_vector
