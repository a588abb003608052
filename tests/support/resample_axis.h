// A resampling axis with its own storage (build_resample_axis into vectors), for the tests
// that call the resample kernels directly.
#pragma once

#include <vector>

#include "simd/channel_kernels.h"

namespace ubd::test {

struct Axis {
  std::vector<int> begin, index;
  std::vector<float> weight;
  ResampleAxis axis;
  Axis(int src, int dst)
      : begin(dst + 1), index(resample_axis_capacity(src, dst)), weight(resample_axis_capacity(src, dst)) {
    build_resample_axis(src, dst, begin.data(), index.data(), weight.data(), &axis);
  }
};

}  // namespace ubd::test
