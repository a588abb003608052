// Shared pieces of the vector triangle filter (simd/channels/smoothing/conv_tri_vector.h): the lane policy
// every ISA provides, border reflection, scratch alignment and the row-tail rule.
#pragma once

#include <cstddef>
#include <cstdint>

namespace ubd::conv_tri_vector {
// Internal linkage: each ISA's file compiles its own copy with its own instruction set
// flags (an inline function shared between them could be linked in its AVX2 build).
namespace {

// The lane policy L provides:
//   using V = <vector of floats>;  static constexpr int kLanes;
//   static V load(const float*);  static void store(float*, V);   (unaligned)
//   static V add(V, V);  static V mul(V, V);  static V splat(float);
//   static V add_twice(V a, V b);  // a + 2 * b, rounded as the two separate operations
//   template <int K> static V shift(V a, V b);  // lanes K .. K + kLanes - 1 of a:b, 0 < K < kLanes
//   static constexpr bool kCheapShifts;  // one instruction: the radius >= 2 row pass uses them

// Sample i of a length-n signal mirrored about both ends (as the scalar kernel).
inline int reflect(int i, int n) {
  while (i < 0 || i >= n) i = i < 0 ? -1 - i : 2 * n - 1 - i;
  return i;
}

// Rows carved from scratch start on 64-byte boundaries where there is room (whole-row
// stores that straddle cache lines are slow).
struct ScratchAlign {
  static constexpr int kFloats = 16;
  static std::ptrdiff_t round_up(std::ptrdiff_t v) { return (v + kFloats - 1) / kFloats * kFloats; }
  static float* aligned(float* p) {
    const std::size_t misalign = reinterpret_cast<std::uintptr_t>(p) % (kFloats * sizeof(float));
    return misalign == 0 ? p : p + (kFloats * sizeof(float) - misalign) / sizeof(float);
  }
};

// Calls body(x) for vectors covering [begin, end): whole vectors, then one last vector
// moved back to end - kLanes (overlapping the previous one: it recomputes the same
// values, so callers only use it where no input of the range is written by the loop).
// Returns false, calling nothing, when the range is shorter than one vector.
template <class L, class Body>
bool cover(int begin, int end, Body body) {
  if (end - begin < L::kLanes) return false;
  int x = begin;
  for (; x + L::kLanes <= end; x += L::kLanes) body(x);
  if (x < end) body(end - L::kLanes);
  return true;
}

}  // namespace
}  // namespace ubd::conv_tri_vector
