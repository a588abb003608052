#include "models/trainer/quantized_features.h"

#include <algorithm>
#include <cmath>

#include "models/trainer/parallel.h"

namespace ubd::train {

QuantizedFeatures quantize_features(const std::vector<float>& x, int samples, int features, int threads) {
  QuantizedFeatures q;
  q.features = features;
  q.samples = samples;
  q.bins.assign(static_cast<std::size_t>(features) * samples, 0);
  q.low.assign(features, 0.f);
  q.step.assign(features, 1.f);
  parallel_for(threads, static_cast<std::size_t>(features), [&](std::size_t b, std::size_t e, int) {
    for (std::size_t f = b; f < e; ++f) {
      float lo = INFINITY, hi = -INFINITY;
      for (int i = 0; i < samples; ++i) {
        const float v = x[static_cast<std::size_t>(i) * features + f];
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      // Widen a little so the maximum falls inside the last bin, not on its edge.
      const float span = hi - lo;
      const float step = span > 0 ? span * (1.0f + 1e-5f) / QuantizedFeatures::kBins : 1.0f;
      q.low[f] = lo;
      q.step[f] = step;
      std::uint8_t* row = q.bins.data() + f * static_cast<std::size_t>(samples);
      for (int i = 0; i < samples; ++i) {
        const float v = x[static_cast<std::size_t>(i) * features + f];
        const int bin = static_cast<int>((v - lo) / step);
        row[i] = static_cast<std::uint8_t>(std::clamp(bin, 0, QuantizedFeatures::kBins - 1));
      }
    }
  });
  return q;
}

}  // namespace ubd::train
