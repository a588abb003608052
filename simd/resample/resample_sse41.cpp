// SSE4.1 separable resampling: the schedule of simd/resample/resample_vector.h, 4 lanes, bit-exact
// with simd/resample/resample_scalar.cpp (see there for the operations).
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include <smmintrin.h>

#include "simd/resample/resample_vector.h"
#include "simd/channels/table/channel_kernels_named.h"
#include "simd/lanes/lanes_sse41.h"

namespace ubd::sse41 {
namespace {

struct ResampleLanes : Lanes {
  static void load_transposed(const float* const (&rows)[4], int j, V (&v)[4]) {
    for (int k = 0; k < 4; ++k) v[k] = _mm_loadu_ps(rows[k] + j);
    _MM_TRANSPOSE4_PS(v[0], v[1], v[2], v[3]);
  }
  static void store_transposed(V (&v)[4], float* const (&rows)[4], int j) {
    _MM_TRANSPOSE4_PS(v[0], v[1], v[2], v[3]);
    for (int k = 0; k < 4; ++k) _mm_storeu_ps(rows[k] + j, v[k]);
  }
  static V halve(const float* p, V w0, V w1) {
    const V a = _mm_loadu_ps(p), b = _mm_loadu_ps(p + 4);
    const V even = _mm_shuffle_ps(a, b, _MM_SHUFFLE(2, 0, 2, 0)), odd = _mm_shuffle_ps(a, b, _MM_SHUFFLE(3, 1, 3, 1));
    return _mm_add_ps(_mm_mul_ps(even, w0), _mm_mul_ps(odd, w1));
  }
};

}  // namespace

void resample(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, const ResampleAxis& x,
              const ResampleAxis& y, float ratio, float* scratch) {
  resample_vector::resample<ResampleLanes>(src, src_stride, dst, dst_stride, x, y, ratio, scratch);
}

}  // namespace ubd::sse41
