// Planning of the permute row pass of the vector resample schedule (AVX-512's and AVX2's:
// the passes in simd/resample/resample_permute_rows_avx512.h and simd/resample/resample_permute_rows_avx2.h,
// run by simd/resample/resample_avx512.cpp, simd/resample/resample_avx2.cpp and the fused level passes,
// simd/resample/resample_avx512.cpp and simd/resample/resample_avx2.cpp).
//
// That pass resamples each input row `lanes` consecutive outputs per vector: the input
// samples such a group of outputs reads lie in a short window (at most 2 * lanes samples
// for scales of about 0.5 and up), loaded into two registers; each tap position t of the
// group is then one in-register permute of that window (lane k: the sample output k's tap
// t reads), one product with the tap's weight vector and, from t = 1 on, one sum masked to
// the lanes whose output has a tap t. A lane without tap t keeps its sum as it is (adding a
// zero product instead would turn -0 into +0 and 0 * inf into NaN), so every output is the
// scalar kernel's plain product and in-order sums. The taps depend on x alone, the same for
// every row: this plans them once per call, into a fixed-size plan (on the caller's stack),
// and the pass keeps one group's plan in registers over a batch of rows.
#pragma once

#include <algorithm>
#include <cstdint>
#include <type_traits>

#include "simd/channel_kernels.h"

namespace ubd {

constexpr int kPermuteMaxLanes = 16;  // outputs per vector (AVX-512)
constexpr int kPermuteMaxTaps = 4;    // taps of one output (scales of about 1/3 and up)

// Outputs [d_begin, d_begin + count) reading input samples [base, base + window_len).
// (No member initialisers here and below: a plan lives on the stack of every resample
// call, and zeroing its unused entries each time is wasted work.)
struct ResamplePermuteGroup {
  int d_begin, count;    // count <= lanes
  int base, window_len;  // window_len <= 2 * lanes
  int taps;              // tap positions, 1 .. kPermuteMaxTaps (the axis' largest tap count)
  int first_tap;         // its tap positions: ResamplePermutePlan::tap[first_tap .. first_tap + taps)
  std::uint32_t tap_lanes[kPermuteMaxTaps];  // bit k of tap_lanes[t]: output d_begin + k has a tap t
};

// One tap position of a group: lane k reads window sample index[k] with weight[k]. A lane
// whose output has no such tap reads its last tap with weight 0, lanes past the group's
// count read sample 0 with weight 0: products that are never summed or stored.
struct alignas(64) ResamplePermuteTap {
  std::int32_t index[kPermuteMaxLanes];
  float weight[kPermuteMaxLanes];
};

struct ResamplePermutePlan {
  // Limits: 96 groups (up to 1536 outputs of 16 lanes) and 256 tap positions (32 KB), so for
  // outputs of 3 or 4 taps the tap positions bind first (85 or 64 groups).
  static constexpr int kMaxGroups = 96;
  static constexpr int kMaxTaps = 256;
  int groups;
  ResamplePermuteGroup group[kMaxGroups];
  ResamplePermuteTap tap[kMaxTaps];
};

// Cuts x greedily into groups of up to `lanes` (<= kPermuteMaxLanes) consecutive outputs
// whose taps read at most 2 * lanes consecutive samples from the group's first output's first
// tap on, and fills their permute indices, weights and lane masks. False when x does not fit
// this pass: an output without taps or with more than kPermuteMaxTaps, taps of one output
// that do not read consecutive samples, one output reading more than the window alone, or
// more groups or tap positions than the plan holds (the caller then takes another schedule).
// The specification of simd/resample/resample_plan_avx512.h and simd/resample/resample_plan_avx2.h, which
// build the same plan faster.
bool plan_resample_permute(const ResampleAxis& x, int lanes, ResamplePermutePlan* plan);

// Slots per output of x's plan: its largest tap count; 0 when some output has no tap.
// (Shared by the planners; larger than kPermuteMaxTaps: x does not fit.)
int resample_permute_slots(const ResampleAxis& x);

namespace {  // internal linkage: ISA-flagged planners instantiate it with their own flags

// Input rows the permute row pass runs next, from row `done` of `rows` on: up to row `need`,
// and at least `batch` (each group's plan is loaded once per batch) while rows remain.
inline int permute_rows_next(int done, int need, int rows, int batch) {
  return std::min(std::max(need - done, batch), rows - done);
}

// The planners' shared entry: clears the plan, then runs plan_groups(std::integral_constant<int,
// S>{}) for x's slot count S in 1 .. kPermuteMaxTaps (each planner's loop is a template on S);
// false for an axis with an output without taps, or with more than kPermuteMaxTaps.
// The group of `count` outputs from d_begin, reading [base, base + window_len), with `taps` tap
// positions from plan.tap[first_tap]; no lanes in them yet (tap_lanes 0).
inline ResamplePermuteGroup permute_group(int d_begin, int count, int base, int window_len, int taps, int first_tap) {
  ResamplePermuteGroup g;
  g.d_begin = d_begin;
  g.count = count;
  g.base = base;
  g.window_len = window_len;
  g.taps = taps;
  g.first_tap = first_tap;
  for (int t = 0; t < kPermuteMaxTaps; ++t) g.tap_lanes[t] = 0;
  return g;
}

// The group-by-group loop of the vector planners: plan_group(d, first_tap, group) fills the
// group that starts at output d, with kSlots tap positions from plan->tap[first_tap], and
// returns its output count (0: the axis does not fit the plan).
template <int kSlots, class PlanGroup>
bool plan_each_group(const ResampleAxis& x, ResamplePermutePlan* plan, PlanGroup plan_group) {
  int groups = 0, used = 0;
  for (int d = 0; d < x.dst_len;) {
    if (groups == ResamplePermutePlan::kMaxGroups || used + kSlots > ResamplePermutePlan::kMaxTaps) return false;
    const int count = plan_group(d, used, plan->group[groups]);
    if (count == 0) return false;
    ++groups;
    used += kSlots;
    d += count;
  }
  plan->groups = groups;
  return true;
}

template <class PlanGroups>
bool plan_by_slot_count(const ResampleAxis& x, ResamplePermutePlan* plan, PlanGroups plan_groups) {
  static_assert(kPermuteMaxTaps == 4, "one case per slot count");
  plan->groups = 0;
  if (x.dst_len <= 0) return false;
  switch (resample_permute_slots(x)) {
    case 1: return plan_groups(std::integral_constant<int, 1>{});
    case 2: return plan_groups(std::integral_constant<int, 2>{});
    case 3: return plan_groups(std::integral_constant<int, 3>{});
    case 4: return plan_groups(std::integral_constant<int, 4>{});
    default: return false;
  }
}

}  // namespace

}  // namespace ubd
