// One pixel's contribution to its cell's orientation histogram (gradHist, softBin = 0), the
// definition shared by the scalar kernel and the vector kernels' leftover cells. Include it
// after the no-contraction header (simd/lanes/fp_contract_off.h): the products must not
// fuse into the subtraction.
//
// o = ori * n / pi, b0 = (int)o (truncation), f = o - b0; b0 wraps to 0 when it reaches n,
// b1 = b0 + 1 wraps to 0 at n; with m = mag / bin^2 the pixel adds m - f*m to bin b0 and
// f*m to bin b1 of its cell.
#pragma once

#include <cstddef>

namespace ubd::grad_hist_pixel {
// Internal linkage: included by files built with different instruction-set flags.
namespace {

constexpr float kPi = 3.14159265f;  // the reference's PI (float)

struct Quantiser {
  int orient_count;
  float orient_scale;  // orient_count / pi
  float norm;          // 1 / bin / bin
  Quantiser(int orients, int bin)
      : orient_count(orients), orient_scale(static_cast<float>(orients) / kPi),
        norm(1 / static_cast<float>(bin) / static_cast<float>(bin)) {}

  // cell points at the cell's bin-0 accumulator; bins are channel_stride apart.
  void add(float ori, float mag, float* cell, std::size_t channel_stride) const {
    const float o = ori * orient_scale;
    int b0 = static_cast<int>(o);
    const float frac = o - static_cast<float>(b0);
    if (b0 >= orient_count) b0 = 0;
    int b1 = b0 + 1;
    if (b1 == orient_count) b1 = 0;
    const float m = mag * norm;
    const float m1 = frac * m;
    cell[b0 * channel_stride] += m - m1;
    cell[b1 * channel_stride] += m1;
  }
};

}  // namespace
}  // namespace ubd::grad_hist_pixel
