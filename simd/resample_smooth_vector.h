// The fused level pass of the vector ISAs (ChannelKernels::resample_smooth, radius 1): one
// plane resampled and post-smoothed in one sweep down its rows. Instantiated by the AVX2 and
// AVX-512 resample_smooth.cpp files with a lane policy that serves both schedules it drives
// (simd/resample_lanes.h and simd/conv_tri_lanes.h); include it after the ISA's
// fp_contract_off.h, and only from those files.
//
// Bit-exact with the composition that specifies the entry (resample into dst, then conv_tri
// radius 1 in place): the resample's output rows come from its column pass
// (simd/resample_columns.h) as in simd/resample_vector.h, in order, and each is handed at
// once to the radius-1 filter's in-place step (simd/conv_tri_radius1.h: row-filter it into a
// ring of three rows, emit the output row above it). So dst row d is written by the
// resample, read back from L1 by the filter, and overwritten with its smoothed values one
// row later: no plane-sized intermediate (the composition wrote one, a ~65 KB plane that had
// left L1 when the filter read it). Per element the operations are those of the two kernels.
//
// The row pass is the caller's (advance_rows, as in resample_vector::fused_passes): the ISA
// files plan their permute row pass once per level and run it over every plane.
#pragma once

#include <algorithm>
#include <cstddef>

#include "simd/channel_kernels.h"
#include "simd/conv_tri_lanes.h"
#include "simd/conv_tri_radius1.h"
#include "simd/resample_columns.h"

namespace ubd::resample_smooth_vector {
namespace {  // internal linkage, see resample_lanes.h

// The three ring rows of the radius-1 filter in smooth_scratch, laid out as
// conv_tri_vector::Radius1::run lays them out for the same plane size (aligned rows with a
// tail area where conv_tri_scratch_floats() leaves room, else packed rows).
template <class L>
struct Ring {
  float* base;
  std::ptrdiff_t stride;
  int tail;  // where a row's last (overlapping) vector goes: see Radius1::row_vectors

  Ring(float* scratch, int width, int height) {
    using conv_tri_vector::ScratchAlign;
    constexpr int kA = ScratchAlign::kFloats;
    const int rows = height < 3 ? height : 3;
    const std::ptrdiff_t padded = ScratchAlign::round_up(width) + 2 * kA;
    const bool room = static_cast<std::size_t>(2 * kA + rows * padded) <= conv_tri_scratch_floats(width, height);
    base = room ? ScratchAlign::aligned(scratch) + kA - 1 : scratch;
    stride = room ? padded : width;
    tail = room ? static_cast<int>(ScratchAlign::round_up(width)) + 1 : width - 1 - L::kLanes;
  }
  float* slot(int j) const { return base + static_cast<std::ptrdiff_t>(j % 3) * stride; }
};

// dst = conv_tri(ratio * resample(src), 1) for one plane whose scratch rows
// advance_rows(done, need) row-resamples (see resample_vector::fused_passes). dst must not
// overlap the plane's source.
template <class L, class AdvanceRows>
void plane(const ResampleAxis& x, const ResampleAxis& y, float ratio, float* dst, std::ptrdiff_t dst_stride,
           float* resample_scratch, float* smooth_scratch, AdvanceRows&& advance_rows) {
  using Filter = conv_tri_vector::Radius1<L>;
  const int width = x.dst_len, height = y.dst_len;
  const Ring<L> ring(smooth_scratch, width, height);
  int done = 0;
  for (int d = 0; d < height; ++d) {
    int need = 0;
    for (int t = y.begin[d]; t < y.begin[d + 1]; ++t) need = std::max(need, y.index[t] + 1);
    if (need > done) done = advance_rows(done, need);
    float* row = dst + d * dst_stride;
    resample_vector::ColumnPass<L>::row(resample_scratch, width, y, d, ratio, row);
    // Radius1::run's steps with src = dst: row d is filtered into slot d, and output row
    // d - 1 (whose own source row is already in the ring) is emitted over its source.
    if (d == 0)
      Filter::filter_row(row, ring.slot(0), width, ring.tail);
    else
      Filter::fused(row, ring.slot(d > 1 ? d - 2 : 0), ring.slot(d - 1), ring.slot(d), row - dst_stride, width,
                    ring.tail);
  }
  const int last = height - 1;
  Filter::column(ring.slot(last > 0 ? last - 1 : 0), ring.slot(last), ring.slot(last), dst + last * dst_stride, width,
                 ring.tail);
}

}  // namespace
}  // namespace ubd::resample_smooth_vector
