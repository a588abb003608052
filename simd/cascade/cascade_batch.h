// The batch bookkeeping of the vector packed-tree kernels (depth 2, 3, 4) (DESIGN.md section 4, tests in
// tests/unit/cascade_kernels_test.cpp); the schedule itself is written once, over a lane
// binding per ISA, in simd/cascade/cascade_vector.h.
//
// Nearly every window dies within the first few trees (AcfInria on peds30: 80% at tree 3,
// 99.8% by tree 32), so one vector of adjacent windows kept until its last lane dies runs
// mostly empty. Instead the kernels work breadth-first on a batch of windows:
//   1. "first trees": every window of a row segment runs the first few trees, adjacent
//      windows one per lane (contiguous loads, the segment's rest in a vector that ends at
//      the segment end), without branching on the outcome;
//   2. the windows still alive are appended, in row-major order, to a survivor list
//      (window offset, running score, window index);
//   3. "list trees": one tree at a time over the whole list, lanes full (gathers), the
//      list compacted after each tree, up to tree kListTrees;
//   4. "last trees": the few windows still alive (hits among them) in vectors of adjacent
//      windows again (AVX-512: 8 per vector, not 16), each vector until its lanes die; a
//      single live lane goes on alone on the scalar path (same additions).
// Every window still gets the scalar twin's additions in the same order and stops at the
// same tree; the list stays in row-major order, so survivors come out as the scalar ones do.
#pragma once

#include <cstdint>

#include "simd/cascade/cascade_packed_walk.h"
#include "simd/cascade_kernels.h"

namespace ubd::cascade_batch {
// Internal linkage: each ISA's cascade file compiles its own copy with its own instruction
// set flags (an inline function shared between them could be linked in its AVX2 build).
namespace {

// Windows one batch holds: small enough for the stack, large enough that the later-tree
// passes rarely run a part-empty vector.
constexpr int kCapacity = 512;
// Trees every window runs before the first compaction: chosen per grid by first_trees().
// Tree from which the (few, spatially clustered) windows still alive go back to vectors of
// adjacent windows, where a node costs one contiguous load instead of a gather.
constexpr int kListTrees = 16;
static_assert(kListTrees <= 64, "first_trees() counts the survivors of at most 64 trees");

// Survivors of one batch, row-major. `Slack` extra entries let a vector store the whole
// register at the list end.
template <int Slack>
struct SurvivorList {
  alignas(64) std::int32_t offset[kCapacity + Slack] = {};  // window origin - grid origin, in floats
  alignas(64) float score[kCapacity + Slack];
  alignas(64) std::int32_t index[kCapacity + Slack];  // r * cols + c
  int count = 0;
};

// Largest window offset a list holds. Lanes hold window offsets and indices as int32; with
// offsets below 2^30 a lane may add a difference of two node offsets of up to 2^30 either way
// and stay an int32. Grids too large for that (far beyond any frame the engine accepts) go to
// the scalar reference instead.
constexpr long long kMaxLaneOffset = 1LL << 30;
inline bool fits_lanes(const CascadeGrid& grid) {
  if (grid.rows <= 0 || grid.cols <= 0) return true;
  if (grid.row_step < 0 || grid.col_step < 0) return false;
  const long long last = static_cast<long long>(grid.rows - 1) * grid.row_step +
                         static_cast<long long>(grid.cols - 1) * grid.col_step;
  return last <= kMaxLaneOffset && static_cast<long long>(grid.rows) * grid.cols <= kMaxLaneOffset;
}

// Windows sampled by first_trees().
constexpr int kProbeWindows = 32;

// How many trees every window runs before the first compaction, at most `limit` (<= 64): the
// first tree count after which fewer than 1/`rarity` of a sample of the grid's windows are
// still alive. Until then adjacent windows are cheaper to run (contiguous loads, even with
// most lanes dead) than listed ones (a load per lane and node). How much cheaper is the
// ISA's `rarity`; where the count lands depends on the model (peds30 with rarity 8: AcfInria
// mostly 5 or 7 trees, the trained upper-body models 10 to 16) and on the image. Any choice
// gives the same scores.
template <int D>
inline int first_trees(const CascadePackedModel<D>& model, const CascadeGrid& grid, int limit, int rarity) {
  if (limit <= 1 || grid.rows <= 0 || grid.cols <= 0) return limit < 1 ? 0 : limit;
  int alive_after[64] = {};  // [t]: sampled windows still alive after tree t
  const long long windows = static_cast<long long>(grid.rows) * grid.cols;
  const int samples = windows < kProbeWindows ? static_cast<int>(windows) : kProbeWindows;
  for (int i = 0; i < samples; ++i) {
    const long long w = samples > 1 ? i * (windows - 1) / (samples - 1) : 0;
    const float* window = grid.origin + (w / grid.cols) * grid.row_step + (w % grid.cols) * grid.col_step;
    float h = 0.f;
    for (int t = 0; t < limit; ++t) {
      const CascadeTree<D>& tree = model.trees[t];
      h += cascade_packed::packed_leaf<D>(tree, model.offsets + CascadeTree<D>::kSplits * t, window);
      if (h <= tree.stage_threshold) break;
      ++alive_after[t];
    }
  }
  for (int t = 0; t < limit; ++t)
    if (rarity * alive_after[t] < samples) return t + 1;
  return limit;
}

// Drives a kernel over the grid in row-major order: `first(list, r, c0, len)` appends the
// survivors of the first trees of windows (r, c0 .. c0+len-1) to `list`; when the list is
// full (and at the end) `finish(list, found)` runs the rest of the trees over it and writes
// its survivors from hit number `found` on, returning the new count. Returns the number of
// surviving windows.
template <int Slack, class First, class Finish>
int scan(const CascadeGrid& grid, SurvivorList<Slack>& list, First first, Finish finish) {
  int found = 0;
  list.count = 0;
  for (int r = 0; r < grid.rows; ++r) {
    for (int c0 = 0; c0 < grid.cols; c0 += kCapacity) {
      const int len = grid.cols - c0 < kCapacity ? grid.cols - c0 : kCapacity;
      if (list.count + len > kCapacity) {
        found = finish(list, found);
        list.count = 0;
      }
      first(list, r, c0, len);
    }
  }
  return finish(list, found);
}

// Splits the list into runs of windows of one row that fit in `lanes` adjacent windows
// starting at `start` (the first listed window, moved left so the run stays inside the row):
// `run(r, start, lane_mask, scores)` gets the listed windows' lanes and running scores.
// Grids narrower than `lanes` get runs of one window each and start = that window.
template <int Lanes, int Slack, class Run>
void for_each_run(const SurvivorList<Slack>& list, int cols, Run run) {
  int i = 0;
  while (i < list.count) {
    const int r = list.index[i] / cols;
    const int c = list.index[i] % cols;
    float scores[Lanes] = {};
    if (cols < Lanes) {
      scores[0] = list.score[i++];
      run(r, c, 1, scores);
      continue;
    }
    const int start = c < cols - Lanes ? c : cols - Lanes;
    const int first_index = r * cols + start;
    int mask = 0;
    for (; i < list.count && list.index[i] < first_index + Lanes; ++i) {
      const int lane = list.index[i] - first_index;
      scores[lane] = list.score[i];
      mask |= 1 << lane;
    }
    run(r, start, mask, scores);
  }
}

}  // namespace
}  // namespace ubd::cascade_batch
