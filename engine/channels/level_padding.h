// Border padding of one pyramid level plane (the toolbox's imPad, 'replicate' or 0).
#pragma once

#include <cstddef>

namespace ubd {

// `plane` holds (inner_h + 2*pad_h) rows of row_stride floats whose interior
// [pad_h, pad_h + inner_h) x [pad_w, pad_w + inner_w) is filled; fills the border either with
// the nearest interior value (replicate) or with zeros.
void pad_plane(float* plane, std::ptrdiff_t row_stride, int inner_h, int inner_w, int pad_h, int pad_w, bool replicate);

}  // namespace ubd
