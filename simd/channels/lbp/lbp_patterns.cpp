// The LBP pattern table (simd/channels/lbp/lbp_patterns.h): each of the 256 patterns' value read off the
// scalar kernel, once, into static storage. prepare_channel_kernels() builds it, so that the
// first frame's first lbp call does not.
#include "simd/channels/lbp/lbp_patterns.h"

#include "simd/channels/table/channel_scalar.h"

namespace ubd {
namespace {

struct PatternValues {
  float value[kLbpPatterns];
  PatternValues() {
    // Neighbour p of the scalar definition at (dy, dx), counter-clockwise from the east.
    const int dy[8] = {0, -1, -1, -1, 0, 1, 1, 1}, dx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
    for (int pattern = 0; pattern < kLbpPatterns; ++pattern) {
      float plane[9];
      plane[4] = 0.5f;
      for (int p = 0; p < 8; ++p) plane[(1 + dy[p]) * 3 + 1 + dx[p]] = (pattern >> p) & 1 ? 1.0f : 0.0f;
      float out[3];
      scalar::lbp_span(plane, 3, 3, 3, 1, 1, 2, out);
      value[pattern] = out[1];
    }
  }
};

}  // namespace

const float* lbp_pattern_values() {
  static const PatternValues values;  // built once (thread-safe static), no heap
  return values.value;
}

}  // namespace ubd
