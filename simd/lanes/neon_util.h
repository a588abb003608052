// Small NEON helpers shared by the channel kernels, written with intrinsics that exist on
// both AArch64 and ARMv7 NEON (no vmaxvq/vaddvq/vqtbl/vdivq, which ARMv7 lacks).
#pragma once

#include <arm_neon.h>

#include <cstdint>

namespace ubd::neon {

// True when any lane of a comparison mask is set.
inline bool any_lane(uint32x4_t mask) {
  const uint32x2_t folded = vorr_u32(vget_low_u32(mask), vget_high_u32(mask));
  return (vget_lane_u32(folded, 0) | vget_lane_u32(folded, 1)) != 0;
}

// table[index[i]] for the 4 lanes (NEON has no gather: four scalar loads).
inline float32x4_t lookup4(const float* table, int32x4_t index) {
  float32x4_t r = vdupq_n_f32(table[vgetq_lane_s32(index, 0)]);
  r = vsetq_lane_f32(table[vgetq_lane_s32(index, 1)], r, 1);
  r = vsetq_lane_f32(table[vgetq_lane_s32(index, 2)], r, 2);
  r = vsetq_lane_f32(table[vgetq_lane_s32(index, 3)], r, 3);
  return r;
}
inline uint32x4_t lookup4(const std::uint32_t* table, int32x4_t index) {
  uint32x4_t r = vdupq_n_u32(table[vgetq_lane_s32(index, 0)]);
  r = vsetq_lane_u32(table[vgetq_lane_s32(index, 1)], r, 1);
  r = vsetq_lane_u32(table[vgetq_lane_s32(index, 2)], r, 2);
  r = vsetq_lane_u32(table[vgetq_lane_s32(index, 3)], r, 3);
  return r;
}

}  // namespace ubd::neon
