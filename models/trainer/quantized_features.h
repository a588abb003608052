// Per-feature quantisation of the training matrix into 256 bins (the toolbox's scheme:
// bins of equal width between the feature's minimum and maximum over the training set), so
// that a split search is a 256-bin weighted histogram per feature.
#pragma once

#include <cstdint>
#include <vector>

namespace ubd::train {

struct QuantizedFeatures {
  static constexpr int kBins = 256;
  int features = 0;
  int samples = 0;
  std::vector<std::uint8_t> bins;  // feature-major: bins[f * samples + i]
  std::vector<float> low, step;    // per feature

  const std::uint8_t* row(int f) const { return bins.data() + static_cast<std::size_t>(f) * samples; }
  // The float threshold equivalent to "bin <= b goes left": x < low + (b + 1) * step.
  float threshold(int f, int b) const { return low[f] + static_cast<float>(b + 1) * step[f]; }
};

// x is sample-major (x[i * features + f]).
QuantizedFeatures quantize_features(const std::vector<float>& x, int samples, int features, int threads);

}  // namespace ubd::train
