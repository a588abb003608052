// Planning of the transposed row pass of the vector resample schedule
// (simd/resample/resample_rows.h).
//
// That pass resamples N input rows at once with one row per vector lane: every lane then
// has the same taps, so each output is a plain sequence of vector products and sums in the
// scalar order (no per-lane masks or gathers). The input samples a run of outputs reads are
// first transposed into a fixed stack window; this splits an axis into runs of consecutive
// outputs that fit the window and a tap limit.
#pragma once

#include "simd/channel_kernels.h"

namespace ubd {

struct ResampleRowChunk {
  int d_begin = 0, d_end = 0;            // outputs [d_begin, d_end)
  int window_begin = 0, window_end = 0;  // input samples their taps read, [window_begin, window_end)
};

// The longest run of outputs from d_begin whose taps read at most max_window consecutive
// input samples and number at most max_taps. d_end == d_begin when output d_begin alone
// exceeds either limit or has no tap (the caller computes it otherwise).
ResampleRowChunk resample_row_chunk(const ResampleAxis& x, int d_begin, int max_window, int max_taps);

}  // namespace ubd
