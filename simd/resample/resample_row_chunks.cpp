// See simd/resample/resample_row_chunks.h. Plain C++ (compiled without ISA flags): shared by the
// SSE4.1, AVX2 and NEON instantiations of the schedule.
#include "simd/resample/resample_row_chunks.h"

#include <algorithm>

namespace ubd {

ResampleRowChunk resample_row_chunk(const ResampleAxis& x, int d_begin, int max_window, int max_taps) {
  ResampleRowChunk c;
  c.d_begin = c.d_end = d_begin;
  int lo = x.src_len, hi = -1;
  for (int d = d_begin; d < x.dst_len; ++d) {
    const int first = x.begin[d], end = x.begin[d + 1];
    if (end <= first || end - x.begin[d_begin] > max_taps) break;
    int out_lo = lo, out_hi = hi;
    for (int t = first; t < end; ++t) {
      out_lo = std::min(out_lo, x.index[t]);
      out_hi = std::max(out_hi, x.index[t]);
    }
    if (out_hi - out_lo + 1 > max_window) break;
    lo = out_lo;
    hi = out_hi;
    c.d_end = d + 1;
  }
  if (c.d_end > c.d_begin) {
    c.window_begin = lo;
    c.window_end = hi + 1;
  }
  return c;
}

}  // namespace ubd
