// The trainer's boosted model: complete binary trees of depth 1..kMaxTreeDepth over the window
// feature vector, with the detector's cascade rule (sum leaves; reject once the running sum <=
// stage threshold).
//
// Tree layout (the blob's: node n's children are 2n+1 and 2n+2): splits 0 .. 2^depth - 2 in level
// order, leaves 0 .. 2^depth - 1 from left to right. At depth 2: split 0 is the root, split 1 its
// left child, split 2 its right child; leaves 0..3 are left-left, left-right, right-left,
// right-right. A split goes left when feature < threshold.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ubd::train {

constexpr int kMaxTreeDepth = 4;

struct BoostedTree {
  static constexpr int kMaxSplits = (1 << kMaxTreeDepth) - 1;
  int depth = 2;
  int feature[kMaxSplits] = {};
  float threshold[kMaxSplits] = {};
  std::uint8_t bin[kMaxSplits] = {};  // the same splits on quantised data: left when bin <= this
  float leaf[kMaxSplits + 1] = {};

  int splits() const { return (1 << depth) - 1; }
  int leaves() const { return 1 << depth; }
};

inline int leaf_index(const BoostedTree& t, const float* x) {
  int n = 0;
  for (int level = 0; level < t.depth; ++level) n = 2 * n + (x[t.feature[n]] < t.threshold[n] ? 1 : 2);
  return n - t.splits();
}

struct BoostedModel {
  std::vector<BoostedTree> trees;
  // Reject once the running sum <= stage_thresholds[t] after tree t; empty = the toolbox's
  // constant -1 (cascade_calibration.h fills it).
  std::vector<float> stage_thresholds;
  int feature_count = 0;

  float stage_threshold(std::size_t t) const { return t < stage_thresholds.size() ? stage_thresholds[t] : -1.0f; }

  // Running sum with early rejection; *rejected tells whether the cascade stopped early
  // (then the returned value is the partial sum, <= that stage's threshold).
  float score(const float* x, bool* rejected = nullptr) const {
    float h = 0;
    for (std::size_t t = 0; t < trees.size(); ++t) {
      h += trees[t].leaf[leaf_index(trees[t], x)];
      if (h <= stage_threshold(t)) {
        if (rejected) *rejected = true;
        return h;
      }
    }
    if (rejected) *rejected = false;
    return h;
  }
};

}  // namespace ubd::train
