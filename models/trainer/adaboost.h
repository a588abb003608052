// Boosting of complete trees (depth 2 by default, the paper's) on quantised features.
//
// Every split is chosen the toolbox's way: over all features and the 255 bin boundaries,
// the one minimising the weighted classification error of its two sides
// (min(Wpos, Wneg) left + right). Two leaf rules:
//  - discrete AdaBoost (the toolbox): each leaf votes +-1 by its weight majority, the tree
//    gets alpha = 0.5 ln((1 - err) / err), clipped to [-5, 5];
//  - real AdaBoost (Schapire-Singer confidence-rated): leaf = 0.5 ln(Wpos / Wneg) of the
//    samples reaching it, smoothed and clipped to [-4, 4] (better-calibrated scores).
// Sample weights start at 1/2 per class and are multiplied by exp(-y h) after every tree.
// Deterministic: features are split into fixed chunks per thread, ties go to the lowest index.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "models/trainer/boosted_trees.h"
#include "models/trainer/quantized_features.h"

namespace ubd::train {

enum class BoostKind { kDiscrete, kReal };

struct BoostOptions {
  int trees = 2048;
  BoostKind kind = BoostKind::kDiscrete;
  int tree_depth = 2;  // 1..kMaxTreeDepth
  int threads = 2;
  std::string progress_label = "boosting";
};

struct BoostStats {
  double first_error = 0, last_error = 0;  // weighted training error of the first / last tree
  double seconds = 0;
};

// labels[i] is +1 (upper body) or -1.
BoostedModel boost_trees(const QuantizedFeatures& data, const std::vector<std::int8_t>& labels,
                         const BoostOptions& options, BoostStats* stats);

}  // namespace ubd::train
