// See simd/resample/resample_permute_plan.h. Plain C++ (compiled without ISA flags).
//
// The plan is built on every resample call (once per channel plane of a pyramid level), so
// it is one tight pass over the outputs, without branches on their tap counts (1, 2 or 3
// vary irregularly along an axis; loops per output's taps, a min/max over them and the
// group state kept in the plan measured 1.3 us for a 147-output axis, a third of the row
// pass it plans; this form 0.4 us). Every output fills the axis' largest tap count of slots
// of its lane: slot k reads tap min(k, n - 1) (an index inside the window), with the tap's
// weight when k < n, else weight 0 and its lane off in the slot's mask. The taps of one
// output must read consecutive samples (as build_resample_axis gives them): its window is
// then [first tap, last tap]. A group's window runs from its first output's first tap (an
// output starting before it starts the next group) to the largest last tap, so its base is
// known as the group starts and the indices are stored window-relative right away.
#include "simd/resample/resample_permute_plan.h"

#include <algorithm>

namespace ubd {

namespace {

// The group of `count` outputs from d_begin, its `slots` taps at tap[0 ..), their lanes past
// `count` cleared.
ResamplePermuteGroup finish_group(int d_begin, int count, int base, int hi, int first_tap, int lanes, int slots,
                                  const std::uint32_t* masks, ResamplePermuteTap* tap) {
  ResamplePermuteGroup g = permute_group(d_begin, count, base, hi - base + 1, slots, first_tap);
  for (int t = 0; t < slots; ++t) g.tap_lanes[t] = masks[t];
  for (int t = 0; t < slots; ++t) {
    for (int k = count; k < lanes; ++k) {
      tap[t].index[k] = 0;
      tap[t].weight[k] = 0.0f;
    }
  }
  return g;
}

// The groups of x with kSlots slots per output (a compile-time count: the slot loop
// unrolls and the lane masks stay in registers).
template <int kSlots>
bool plan_groups(const ResampleAxis& x, int lanes, ResamplePermutePlan* plan) {
  constexpr int slots = kSlots;
  const int* const begin = x.begin;
  const int* const index = x.index;
  const float* const weight = x.weight;
  // The open group, in locals (in the plan, its fields would be reloaded after every slot
  // store: they could alias the int indices).
  const int window = 2 * lanes;
  int groups = 0, d_begin = 0, count = 0, base = 0, hi = -1, first_tap = 0;
  std::uint32_t masks[kPermuteMaxTaps] = {};
  bool consecutive = true;
  for (int d = 0; d < x.dst_len; ++d) {
    const int first = begin[d], n = begin[d + 1] - first, last = first + n - 1;
    const int o_lo = index[first], o_hi = index[last];
    if (count == lanes || (count > 0 && (std::max(hi, o_hi) - base + 1 > window || o_lo < base))) {  // d starts a group
      if (groups + 1 == ResamplePermutePlan::kMaxGroups) return false;
      plan->group[groups++] = finish_group(d_begin, count, base, hi, first_tap, lanes, slots, masks,
                                           plan->tap + first_tap);
      first_tap += slots;
      d_begin = d;
      count = 0;
      std::fill(masks, masks + kPermuteMaxTaps, 0u);
    }
    if (first_tap + slots > ResamplePermutePlan::kMaxTaps || o_hi - o_lo + 1 > window) return false;
    base = count == 0 ? o_lo : base;
    hi = count == 0 ? o_hi : std::max(hi, o_hi);
    ResamplePermuteTap* tap = plan->tap + first_tap;
    for (int k = 0; k < slots; ++k) {
      const int t = std::min(first + k, last);
      const bool real = k < n;
      tap[k].index[count] = index[t] - base;
      tap[k].weight[count] = real ? weight[t] : 0.0f;
      masks[k] |= static_cast<std::uint32_t>(real) << count;
      consecutive &= !real || index[t] == o_lo + k;
    }
    ++count;
  }
  plan->group[groups++] = finish_group(d_begin, count, base, hi, first_tap, lanes, slots, masks, plan->tap + first_tap);
  plan->groups = groups;
  return consecutive;
}

}  // namespace

int resample_permute_slots(const ResampleAxis& x) {
  int slots = 0, fewest = kPermuteMaxTaps;  // (flat loops: they vectorise)
  for (int d = 0; d < x.dst_len; ++d) {
    slots = std::max(slots, x.begin[d + 1] - x.begin[d]);
    fewest = std::min(fewest, x.begin[d + 1] - x.begin[d]);
  }
  return fewest < 1 ? 0 : slots;
}

bool plan_resample_permute(const ResampleAxis& x, int lanes, ResamplePermutePlan* plan) {
  plan->groups = 0;
  if (lanes < 1 || lanes > kPermuteMaxLanes) return false;
  return plan_by_slot_count(x, plan, [&](auto slots) { return plan_groups<decltype(slots)::value>(x, lanes, plan); });
}

}  // namespace ubd
