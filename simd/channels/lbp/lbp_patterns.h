// The LBP channel's value (code / 9) for each of the 256 neighbour patterns (bit p set when
// neighbour p >= the centre, in the order of simd/channels/lbp/lbp_scalar.cpp), for the vector LBP kernels'
// table lookups. Read off the scalar kernel itself (one 3 x 3 plane per pattern, built once),
// not re-derived, so that no ISA can disagree with the specification. Static storage, no heap.
#pragma once

namespace ubd {

constexpr int kLbpPatterns = 256;

const float* lbp_pattern_values();

}  // namespace ubd
