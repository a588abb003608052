// The trainer's boosted model: depth-2 trees over the window feature vector, with the
// detector's cascade rule (sum leaves; reject once the running sum <= stage threshold).
//
// Tree layout (matches the blob's 7-node trees): split 0 is the root, split 1 its left child,
// split 2 its right child; leaves 0..3 are left-left, left-right, right-left, right-right.
// A split goes left when feature < threshold.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ubd::train {

struct Depth2Tree {
  int feature[3] = {0, 0, 0};
  float threshold[3] = {0, 0, 0};
  std::uint8_t bin[3] = {0, 0, 0};  // the same splits on quantised data: left when bin <= this
  float leaf[4] = {0, 0, 0, 0};
};

inline int leaf_index(const Depth2Tree& t, const float* x) {
  const bool left = x[t.feature[0]] < t.threshold[0];
  const int s = left ? 1 : 2;
  return (left ? 0 : 2) + (x[t.feature[s]] < t.threshold[s] ? 0 : 1);
}

struct BoostedModel {
  std::vector<Depth2Tree> trees;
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
