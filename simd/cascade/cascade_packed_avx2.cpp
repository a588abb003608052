// AVX2 packed soft cascades (depth 2, 3, 4): the schedule of simd/cascade/cascade_vector.h with the 8-lane binding
// of simd/cascade/cascade_lanes_avx2.h. Same additions per window as the scalar twin.
#include "simd/cascade/cascade_lanes_avx2.h"
#include "simd/cascade/cascade_vector.h"

namespace ubd::avx2 {

UBD_CASCADE_PACKED_ENTRIES(CascadeLanes)

}  // namespace ubd::avx2
