#include "models/trainer/cascade_calibration.h"

#include <algorithm>
#include <cmath>

#include "models/trainer/parallel.h"

namespace ubd::train {
namespace {

constexpr float kBaseThreshold = -1.0f;  // the toolbox's constant stage threshold
constexpr float kMargin = 1e-3f;         // keeps float re-summation from landing on a threshold

}  // namespace

CalibrationResult calibrate_cascade(BoostedModel* model, const std::vector<float>& positives, double max_rejection,
                                    int threads) {
  const std::size_t nf = static_cast<std::size_t>(model->feature_count);
  const std::size_t n = nf ? positives.size() / nf : 0;
  const std::size_t T = model->trees.size();
  // Running scores of every positive after every tree (T x n would be large: keep per
  // positive its trace minimum first, choose the kept set, then a second pass for minima).
  std::vector<float> lowest(n);
  auto trace = [&](std::size_t i, auto&& per_stage) {
    const float* row = positives.data() + i * nf;
    float h = 0;
    for (std::size_t t = 0; t < T; ++t) {
      h += model->trees[t].leaf[leaf_index(model->trees[t], row)];
      per_stage(t, h);
    }
  };
  parallel_for(threads, n, [&](std::size_t b, std::size_t e, int) {
    for (std::size_t i = b; i < e; ++i) {
      float m = INFINITY;
      trace(i, [&](std::size_t, float h) { m = std::min(m, h); });
      lowest[i] = m;
    }
  });
  // Drop the floor(max_rejection * n) positives with the lowest trace minimum.
  std::vector<float> sorted = lowest;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t drop = static_cast<std::size_t>(std::floor(max_rejection * static_cast<double>(n)));
  const float keep_from = n ? sorted[std::min(drop, n - 1)] : 0.f;

  const int workers = std::max(1, threads);
  std::vector<std::vector<float>> stage_min(static_cast<std::size_t>(workers), std::vector<float>(T, INFINITY));
  parallel_for(workers, n, [&](std::size_t b, std::size_t e, int w) {
    std::vector<float>& sm = stage_min[static_cast<std::size_t>(w)];
    for (std::size_t i = b; i < e; ++i) {
      if (lowest[i] < keep_from) continue;
      trace(i, [&](std::size_t t, float h) { sm[t] = std::min(sm[t], h); });
    }
  });
  model->stage_thresholds.assign(T, kBaseThreshold);
  CalibrationResult r;
  r.lowest_threshold = kBaseThreshold;
  for (std::size_t t = 0; t < T; ++t) {
    float m = INFINITY;
    for (const auto& sm : stage_min) m = std::min(m, sm[t]);
    if (std::isfinite(m)) model->stage_thresholds[t] = std::min(kBaseThreshold, m - kMargin);
    r.relaxed_stages += model->stage_thresholds[t] < kBaseThreshold;
    r.lowest_threshold = std::min(r.lowest_threshold, model->stage_thresholds[t]);
  }
  std::size_t rejected = 0;
  for (std::size_t i = 0; i < n; ++i) {
    bool rej = false;
    model->score(positives.data() + i * nf, &rej);
    rejected += rej;
  }
  r.positive_rejection = n ? static_cast<double>(rejected) / static_cast<double>(n) : 0.0;
  return r;
}

}  // namespace ubd::train
