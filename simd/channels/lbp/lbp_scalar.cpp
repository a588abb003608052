// Rotation-invariant uniform local binary pattern, LBP_{8,1}^{riu2} (Ojala et al. 2002),
// our own channel definition (it is recorded as such in the model blobs):
//  - neighbours: the 8-neighbourhood at integer offsets (R = 1 without the interpolated
//    diagonals of the paper: cheaper, and exact on every ISA), visited counter-clockwise
//    from the east: (dy, dx) = (0,1) (-1,1) (-1,0) (-1,-1) (0,-1) (1,-1) (1,0) (1,1);
//  - bit p is 1 when neighbour p >= the centre pixel;
//  - borders: coordinates are clamped to the plane (replicated edge pixels);
//  - code: the number of 1 bits when the circular pattern has at most 2 transitions
//    (uniform, codes 0..8), 9 otherwise; the channel holds code / 9.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/table/channel_scalar.h"

namespace ubd {
namespace {

constexpr int kNeighbours = 8;
constexpr int kNonUniformCode = 9;

// riu2 value (code / 9) of each 8-bit pattern.
struct Riu2Table {
  float value[1 << kNeighbours];
  Riu2Table() {
    for (int p = 0; p < (1 << kNeighbours); ++p) {
      int ones = 0, transitions = 0;
      for (int i = 0; i < kNeighbours; ++i) {
        const int bit = (p >> i) & 1, next = (p >> ((i + 1) % kNeighbours)) & 1;
        ones += bit;
        transitions += bit != next;
      }
      const int code = transitions <= 2 ? ones : kNonUniformCode;
      value[p] = static_cast<float>(code) / kNonUniformCode;
    }
  }
};

const float* riu2_table() {
  static const Riu2Table table;  // built once, no heap
  return table.value;
}

}  // namespace

namespace scalar {

void lbp_span(const float* gray, std::ptrdiff_t src_stride, int width, int height, int y, int x_begin, int x_end,
              float* dst_row) {
  const float* table = riu2_table();
  const float* mid = gray + y * src_stride;
  const float* up = y > 0 ? mid - src_stride : mid;
  const float* down = y < height - 1 ? mid + src_stride : mid;
  for (int x = x_begin; x < x_end; ++x) {
    const int l = x > 0 ? x - 1 : x;
    const int r = x < width - 1 ? x + 1 : x;
    const float c = mid[x];
    const int pattern = (mid[r] >= c) | (up[r] >= c) << 1 | (up[x] >= c) << 2 | (up[l] >= c) << 3 | (mid[l] >= c) << 4 |
                        (down[l] >= c) << 5 | (down[x] >= c) << 6 | (down[r] >= c) << 7;
    dst_row[x] = table[pattern];
  }
}

void lbp(const float* gray, std::ptrdiff_t src_stride, int width, int height, float* dst, std::ptrdiff_t dst_stride) {
  for (int y = 0; y < height; ++y) lbp_span(gray, src_stride, width, height, y, 0, width, dst + y * dst_stride);
}

}  // namespace scalar
}  // namespace ubd
