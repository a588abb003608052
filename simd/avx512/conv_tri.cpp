// AVX-512 triangle filter: the schedule of simd/conv_tri_vector.h, 16 columns at a time,
// bit-exact with simd/scalar/conv_tri.cpp (see there for the operations). Against AVX2 the
// gain is the lane shift: one valignd, so the radius >= 2 row pass runs in registers.
#include "simd/avx2/fp_contract_off.h"  // first: the same rule as the AVX2 files (see there)

#include "simd/avx512/channel_kernels_avx512.h"
#include "simd/avx512/intrinsics.h"
#include "simd/conv_tri_vector.h"

namespace ubd::avx512 {
namespace {

struct Lanes {
  using V = __m512;
  static constexpr bool kCheapShifts = true;
  static constexpr int kLanes = 16;
  static V load(const float* p) { return _mm512_loadu_ps(p); }
  static void store(float* p, V v) { _mm512_storeu_ps(p, v); }
  static V add(V a, V b) { return _mm512_add_ps(a, b); }
  static V mul(V a, V b) { return _mm512_mul_ps(a, b); }
  static V splat(float f) { return _mm512_set1_ps(f); }
  // a + 2b in one fused multiply-add: 2b is exact (a power-of-two scaling), so rounding
  // a + 2b once is what the separate multiply and add give (unless 2b overflows, |b| >= 2^127).
  static V add_twice(V a, V b) { return _mm512_fmadd_ps(_mm512_set1_ps(2.0f), b, a); }
  template <int K>
  static V shift(V a, V b) {  // lanes K .. K + 15 of a:b, 0 < K < 16
    return _mm512_castsi512_ps(_mm512_alignr_epi32(_mm512_castps_si512(b), _mm512_castps_si512(a), K));
  }
};

}  // namespace

void conv_tri(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width,
              int height, int radius, float* scratch) {
  conv_tri_vector::conv_tri<Lanes>(src, src_stride, dst, dst_stride, width, height, radius, scratch);
}

}  // namespace ubd::avx512
