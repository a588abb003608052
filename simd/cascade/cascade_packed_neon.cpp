// NEON packed soft cascades (depth 2, 3, 4) (aarch64 and ARMv7): the schedule of simd/cascade/cascade_vector.h with
// 4 windows per vector. Window offsets and indices stay in core registers (ARMv7 moves from
// NEON to core registers are slow), so listed and strided windows are loaded lane by lane
// and the list is compacted by branch-free scalar stores (ARMv7 has neither movemask nor a
// 128-bit table lookup). Same additions per window as the scalar twin.
#include <arm_neon.h>

#include "simd/cascade/cascade_vector.h"
#include "simd/lanes/lanes_neon.h"

namespace ubd::neon {
namespace {

// Four window offsets or indices, one per lane.
struct Lanes4 {
  std::int32_t lane[4];
};

struct CascadeLanes : Lanes {
  using I = Lanes4;
  using Last = CascadeLanes;
  // Listed lanes cost a scalar load each, as with SSE4.1, whose measured best this is.
  static constexpr int kListRarity = 4;
  static constexpr bool kGatherChild = false;

  static M all() { return vdupq_n_u32(0xFFFFFFFFu); }
  static M first_lanes(int n) {
    static const std::int32_t kLane[4] = {0, 1, 2, 3};
    return vcltq_s32(vld1q_s32(kLane), vdupq_n_s32(n));
  }
  // Bit j set when lane j is all ones (lanes are all ones or all zeros).
  static int bits(M m) {
    static const std::uint32_t kBits[4] = {1u, 2u, 4u, 8u};
    const uint32x4_t lane_bits = vandq_u32(m, vld1q_u32(kBits));
    const uint32x2_t folded = vorr_u32(vget_low_u32(lane_bits), vget_high_u32(lane_bits));
    return static_cast<int>(vget_lane_u32(folded, 0) | vget_lane_u32(folded, 1));
  }
  static M from_bits(int mask) {
    static const std::uint32_t kBits[4] = {1u, 2u, 4u, 8u};
    const uint32x4_t lane_bits = vld1q_u32(kBits);
    return vceqq_u32(vandq_u32(vdupq_n_u32(static_cast<std::uint32_t>(mask)), lane_bits), lane_bits);
  }
  static I iota(int start) { return I{{start, start + 1, start + 2, start + 3}}; }
  static I strided(int start, int step, int used) {
    return I{{start, used > 1 ? start + step : start, used > 2 ? start + 2 * step : start,
              used > 3 ? start + 3 * step : start}};
  }
  static I load_offsets(const std::int32_t* p) { return I{{p[0], p[1], p[2], p[3]}}; }
  static I listed_offsets(const std::int32_t* p, M) { return load_offsets(p); }
  static V gather(const float* base, const I& o) {
    float32x4_t v = vdupq_n_f32(base[o.lane[0]]);
    v = vsetq_lane_f32(base[o.lane[1]], v, 1);
    v = vsetq_lane_f32(base[o.lane[2]], v, 2);
    return vsetq_lane_f32(base[o.lane[3]], v, 3);
  }
  // Every lane is written (a dead one is overwritten by the next), so only the vector's own
  // offsets end up in the list.
  static int append_live(cascade_batch::SurvivorList<kLanes>& list, int at, M live, const I& offset, V score,
                         const I& index) {
    const int mask = bits(live);
    float scores[kLanes];
    vst1q_f32(scores, score);
    for (int j = 0; j < kLanes; ++j) {
      list.offset[at] = offset.lane[j];
      list.score[at] = scores[j];
      list.index[at] = index.lane[j];
      at += (mask >> j) & 1;
    }
    return at;
  }
};

}  // namespace

UBD_CASCADE_PACKED_ENTRIES(CascadeLanes)

}  // namespace ubd::neon
