#include "models/trainer/cascade_calibration.h"

#include <algorithm>

#include "models/trainer/parallel.h"

namespace ubd::train {
namespace {

// Up to the largest discrete alpha: enough to keep a positive that the first tree gets wrong.
constexpr float kMaxOffset = 5.0f;
constexpr int kBisectionSteps = 30;
constexpr float kMargin = 1e-3f;

// For each positive: the smallest c that keeps it alive, i.e. max over t of (thr - h_t)/(t+1)
// (h_t the running sum after tree t, without offset); it survives for any c above this.
std::vector<float> survival_offsets(const BoostedModel& m, const std::vector<float>& x, int threads) {
  const std::size_t nf = static_cast<std::size_t>(m.feature_count);
  const std::size_t n = nf ? x.size() / nf : 0;
  std::vector<float> need(n);
  parallel_for(threads, n, [&](std::size_t b, std::size_t e, int) {
    for (std::size_t i = b; i < e; ++i) {
      const float* row = x.data() + i * nf;
      float h = 0, c = -kMaxOffset;
      for (std::size_t t = 0; t < m.trees.size(); ++t) {
        h += m.trees[t].leaf[leaf_index(m.trees[t], row)];
        c = std::max(c, (m.stage_threshold - h) / static_cast<float>(t + 1));
      }
      need[i] = c;
    }
  });
  return need;
}

}  // namespace

CalibrationResult calibrate_cascade(BoostedModel* model, const std::vector<float>& positives, double max_rejection,
                                    float min_offset, int threads) {
  const std::vector<float> need = survival_offsets(*model, positives, threads);
  auto rejected = [&](float c) {
    std::size_t r = 0;
    for (float v : need) r += v >= c;  // survives only when c > v (strictly above threshold)
    return need.empty() ? 0.0 : static_cast<double>(r) / need.size();
  };
  float lo = min_offset, hi = kMaxOffset;
  if (rejected(lo) > max_rejection) {
    for (int k = 0; k < kBisectionSteps; ++k) {
      const float mid = 0.5f * (lo + hi);
      (rejected(mid) > max_rejection ? lo : hi) = mid;
    }
    // Bisection ends a hair above a positive's exact need, where the shifted float sum can
    // round onto the threshold itself: keep a margin.
    lo = hi + kMargin;
  }
  for (auto& t : model->trees)
    for (float& v : t.leaf) v += lo;
  return CalibrationResult{lo, rejected(lo)};
}

}  // namespace ubd::train
