// The gradient schedule's operations (simd/channels/gradient/grad_mag_vector.h) that SSE4.1 and
// AVX2 share but for the vector width, written once on GCC/Clang vector extensions (the int32
// lanes of simd/channels/approx/approx_vector.h), which compile to each ISA's own integer
// instructions. Base of grad_mag_lanes_sse41.h and grad_mag_lanes_avx2.h; AVX-512 has opmask
// forms of its own.
//
// Include simd/lanes/fp_contract_off.h first in every file that includes this one.
#pragma once

#include <cstdint>
#include <cstring>

#include "simd/channels/approx/approx_vector.h"

namespace ubd::grad_mag_x86 {
// Internal linkage: see simd/lanes/lanes_sse41.h.
namespace {

// A: the ISA's lanes with its rcp/rsqrt forms (approx_vector::Approximations).
template <class A>
struct GradMagOps : A {
  using typename A::I;
  using typename A::M;
  using typename A::S;
  using typename A::U;
  using typename A::V;

  // memcpy: the angle mode stores the indices into the float orientation row (no aliasing
  // question for the optimiser); compiles to one vector store.
  static void store_index(std::int32_t* p, I v) { std::memcpy(p, &v, sizeof v); }
  static V xor_sign_of(V v, V s) { return (V)((S)v ^ ((S)s & static_cast<std::int32_t>(0x80000000u))); }
  static I clamp(I v, int lo, int hi) {
    const S x = (S)v, low = S{} + lo, high = S{} + hi;
    const S raised = x > low ? x : low;
    return (I)(raised < high ? raised : high);
  }
  // m2 >= 0 is +inf or NaN where its bits are >= those of +inf.
  static bool any_inf_or_nan(V m2) { return A::any((I)((U)m2 >= 0x7f800000u)); }
  static M below_smallest_normal(V m2) { return (M)((S)m2 < 0x00800000); }
};

}  // namespace
}  // namespace ubd::grad_mag_x86
