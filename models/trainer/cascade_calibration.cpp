#include "models/trainer/cascade_calibration.h"

#include <algorithm>
#include <cmath>

#include "models/trainer/parallel.h"

namespace ubd::train {
namespace {

constexpr float kBaseThreshold = -1.0f;  // the toolbox's constant stage threshold
constexpr float kMargin = 1e-3f;         // keeps float re-summation from landing on a threshold

}  // namespace

ToolboxResult toolbox_stage_thresholds(const ScoreTraces& traces, double max_rejection, int threads,
                                       std::vector<float>* thresholds, const std::vector<std::size_t>* samples) {
  const std::size_t n = samples ? samples->size() : traces.samples();
  const std::size_t T = traces.stages();
  const int workers = std::max(1, threads);
  // Running scores of every positive after every tree (T x n would be large: keep per
  // positive its trace minimum first, choose the kept set, then a second pass for minima).
  std::vector<float> lowest(n);
  parallel_for(workers, n, [&](std::size_t b, std::size_t e, int) {
    std::vector<float> h(T);
    for (std::size_t k = b; k < e; ++k) {
      traces.trace(samples ? (*samples)[k] : k, h.data());
      float m = INFINITY;
      for (float v : h) m = std::min(m, v);
      lowest[k] = m;
    }
  });
  // Drop the floor(max_rejection * n) positives with the lowest trace minimum.
  std::vector<float> sorted = lowest;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t drop = static_cast<std::size_t>(std::floor(max_rejection * static_cast<double>(n)));
  const float keep_from = n ? sorted[std::min(drop, n - 1)] : 0.f;

  std::vector<std::vector<float>> stage_min(static_cast<std::size_t>(workers), std::vector<float>(T, INFINITY));
  parallel_for(workers, n, [&](std::size_t b, std::size_t e, int w) {
    std::vector<float>& sm = stage_min[static_cast<std::size_t>(w)];
    std::vector<float> h(T);
    for (std::size_t k = b; k < e; ++k) {
      if (lowest[k] < keep_from) continue;
      traces.trace(samples ? (*samples)[k] : k, h.data());
      for (std::size_t t = 0; t < T; ++t) sm[t] = std::min(sm[t], h[t]);
    }
  });
  thresholds->assign(T, kBaseThreshold);
  ToolboxResult r;
  r.lowest_threshold = kBaseThreshold;
  for (std::size_t t = 0; t < T; ++t) {
    float m = INFINITY;
    for (const auto& sm : stage_min) m = std::min(m, sm[t]);
    if (std::isfinite(m)) (*thresholds)[t] = std::min(kBaseThreshold, m - kMargin);
    r.relaxed_stages += (*thresholds)[t] < kBaseThreshold;
    r.lowest_threshold = std::min(r.lowest_threshold, (*thresholds)[t]);
  }
  return r;
}

CalibrationResult calibrate_cascade(BoostedModel* model, const std::vector<float>& positives, double max_rejection,
                                    int threads) {
  const std::size_t nf = static_cast<std::size_t>(model->feature_count);
  const std::size_t n = nf ? positives.size() / nf : 0;
  std::vector<float> thresholds;
  const ToolboxResult t = toolbox_stage_thresholds(ModelTraces(*model, positives), max_rejection, threads, &thresholds);
  model->stage_thresholds = thresholds;
  CalibrationResult r;
  r.lowest_threshold = t.lowest_threshold;
  r.relaxed_stages = t.relaxed_stages;
  std::size_t rejected = 0;
  for (std::size_t i = 0; i < n; ++i) {
    bool rej = false;
    model->score(positives.data() + i * nf, &rej);
    rejected += rej;
  }
  r.positive_rejection = n ? static_cast<double>(rejected) / static_cast<double>(n) : 0.0;
  return r;
}

namespace {

std::size_t sample_at(const std::vector<std::size_t>* samples, std::size_t k) { return samples ? (*samples)[k] : k; }

}  // namespace

std::size_t ModelTraces::samples() const {
  const std::size_t nf = static_cast<std::size_t>(model_.feature_count);
  return nf ? rows_.size() / nf : 0;
}

void ModelTraces::trace(std::size_t i, float* h) const {
  const float* row = rows_.data() + i * static_cast<std::size_t>(model_.feature_count);
  float sum = 0;
  for (std::size_t t = 0; t < model_.trees.size(); ++t) {
    sum += model_.trees[t].leaf[leaf_index(model_.trees[t], row)];
    h[t] = sum;
  }
}

TightenResult tighten_stage_thresholds(const ScoreTraces& traces, const std::vector<float>& base, double keep,
                                       int threads, std::vector<float>* thresholds,
                                       const std::vector<std::size_t>* samples) {
  const std::size_t T = traces.stages();
  const std::size_t n = samples ? samples->size() : traces.samples();
  const int workers = std::max(1, threads);
  // Pass 1: which samples the base cascade passes, and their final scores.
  std::vector<float> final_score(n, -INFINITY);
  std::vector<char> passes(n, 0);
  parallel_for(workers, n, [&](std::size_t b, std::size_t e, int) {
    std::vector<float> h(T);
    for (std::size_t k = b; k < e; ++k) {
      traces.trace(sample_at(samples, k), h.data());
      bool pass = T > 0;
      for (std::size_t t = 0; t < T && pass; ++t) pass = h[t] > base[t];
      passes[k] = pass;
      if (pass) final_score[k] = h[T - 1];
    }
  });
  TightenResult r;
  std::vector<float> passing_scores;
  for (std::size_t k = 0; k < n; ++k)
    if (passes[k]) passing_scores.push_back(final_score[k]);
  r.passing = passing_scores.size();
  *thresholds = base;
  if (passing_scores.empty()) return r;
  // Keep the ceil(keep * passing) highest final scores (ties at the cut all kept).
  std::sort(passing_scores.begin(), passing_scores.end());
  const double want = std::ceil(std::clamp(keep, 0.0, 1.0) * static_cast<double>(r.passing));
  const std::size_t kept_target = std::max<std::size_t>(1, static_cast<std::size_t>(want));
  const float keep_from = passing_scores[r.passing - kept_target];

  // Pass 2: per stage, the lowest running score of the kept samples.
  std::vector<std::vector<float>> stage_min(static_cast<std::size_t>(workers), std::vector<float>(T, INFINITY));
  std::vector<std::size_t> kept_per_worker(static_cast<std::size_t>(workers), 0);
  parallel_for(workers, n, [&](std::size_t b, std::size_t e, int w) {
    std::vector<float>& sm = stage_min[static_cast<std::size_t>(w)];
    std::vector<float> h(T);
    for (std::size_t k = b; k < e; ++k) {
      if (!passes[k] || final_score[k] < keep_from) continue;
      ++kept_per_worker[static_cast<std::size_t>(w)];
      traces.trace(sample_at(samples, k), h.data());
      for (std::size_t t = 0; t < T; ++t) sm[t] = std::min(sm[t], h[t]);
    }
  });
  for (std::size_t c : kept_per_worker) r.kept += c;
  for (std::size_t t = 0; t < T; ++t) {
    float m = INFINITY;
    for (const auto& sm : stage_min) m = std::min(m, sm[t]);
    // Every kept sample passed base, so m > base[t]; the max only guards the margin.
    const float tight = std::max(base[t], m - kMargin);
    r.raised_stages += tight > base[t];
    (*thresholds)[t] = tight;
  }
  return r;
}

CascadeCost cascade_cost(const ScoreTraces& traces, const std::vector<float>& thresholds, int threads,
                         const std::vector<std::size_t>* samples) {
  const std::size_t T = traces.stages();
  const std::size_t n = samples ? samples->size() : traces.samples();
  const int workers = std::max(1, threads);
  std::vector<std::size_t> rejected(static_cast<std::size_t>(workers), 0);
  std::vector<double> stages(static_cast<std::size_t>(workers), 0);
  parallel_for(workers, n, [&](std::size_t b, std::size_t e, int w) {
    std::vector<float> h(T);
    for (std::size_t k = b; k < e; ++k) {
      traces.trace(sample_at(samples, k), h.data());
      std::size_t t = 0;
      while (t < T && h[t] > thresholds[t]) ++t;
      rejected[static_cast<std::size_t>(w)] += t < T;
      stages[static_cast<std::size_t>(w)] += static_cast<double>(std::min(t + 1, T));
    }
  });
  CascadeCost c;
  c.samples = n;
  double total = 0;
  for (int w = 0; w < workers; ++w) {
    c.rejected += rejected[static_cast<std::size_t>(w)];
    total += stages[static_cast<std::size_t>(w)];
  }
  c.mean_stages = n ? total / static_cast<double>(n) : 0.0;
  return c;
}

}  // namespace ubd::train
