#include "models/trainer/adaboost.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/cli/progress.h"
#include "models/trainer/parallel.h"
#include "platform/clock.h"

namespace ubd::train {
namespace {

constexpr int kBins = QuantizedFeatures::kBins;
constexpr double kMaxAlpha = 5.0;        // discrete: |alpha| bound (toolbox)
constexpr double kMaxRealLeaf = 4.0;     // real: |leaf| bound
constexpr double kRealSmoothing = 1e-6;  // added to both weight sums of a real leaf
constexpr double kMinError = 1e-10;

struct Split {
  int feature = 0;
  int bin = 0;
  double error = INFINITY;
  double wp[2] = {0, 0}, wn[2] = {0, 0};  // weights going left [0] / right [1]
};

// Best split of the samples `idx` under weights w and labels y.
Split best_split(const QuantizedFeatures& d, const std::vector<int>& idx, const std::vector<double>& w,
                 const std::vector<std::int8_t>& y, int threads) {
  std::vector<Split> per_worker(static_cast<std::size_t>(std::max(1, threads)));
  // Node-local copies in sample order keep the hot loop's weight/label reads sequential.
  double total_p = 0, total_n = 0;
  std::vector<double> wk(idx.size());
  std::vector<int> offset(idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const int i = idx[k];
    wk[k] = w[static_cast<std::size_t>(i)];
    offset[k] = y[i] > 0 ? 0 : kBins;
    (y[i] > 0 ? total_p : total_n) += wk[k];
  }
  parallel_for(threads, static_cast<std::size_t>(d.features), [&](std::size_t b, std::size_t e, int worker) {
    std::vector<double> hist(2 * kBins);
    Split best;
    for (std::size_t f = b; f < e; ++f) {
      std::fill(hist.begin(), hist.end(), 0.0);
      const std::uint8_t* row = d.row(static_cast<int>(f));
      for (std::size_t k = 0; k < idx.size(); ++k) hist[row[idx[k]] + offset[k]] += wk[k];
      double lp = 0, ln = 0;
      for (int bin = 0; bin < kBins - 1; ++bin) {
        lp += hist[bin];
        ln += hist[kBins + bin];
        const double err = std::min(lp, ln) + std::min(total_p - lp, total_n - ln);
        if (err < best.error) {
          best.error = err;
          best.feature = static_cast<int>(f);
          best.bin = bin;
          best.wp[0] = lp, best.wn[0] = ln;
          best.wp[1] = total_p - lp, best.wn[1] = total_n - ln;
        }
      }
    }
    per_worker[static_cast<std::size_t>(worker)] = best;
  });
  // Workers hold increasing feature ranges: strict < keeps the lowest feature on ties.
  Split best = per_worker[0];
  for (std::size_t k = 1; k < per_worker.size(); ++k)
    if (per_worker[k].error < best.error) best = per_worker[k];
  if (!std::isfinite(best.error)) {  // no samples reached the node: any split, empty sides
    best = Split{};
    best.error = 0;
    best.wp[0] = total_p, best.wn[0] = total_n;
  }
  return best;
}

// Trains one tree; fills per-sample leaf index so the caller can update weights.
Depth2Tree train_tree(const QuantizedFeatures& d, const std::vector<double>& w, const std::vector<std::int8_t>& y,
                      BoostKind kind, int threads, std::vector<std::uint8_t>* leaf_of, double* error) {
  std::vector<int> all(static_cast<std::size_t>(d.samples));
  std::iota(all.begin(), all.end(), 0);
  const Split root = best_split(d, all, w, y, threads);
  std::vector<int> side[2];
  const std::uint8_t* r = d.row(root.feature);
  for (int i : all) side[r[i] <= root.bin ? 0 : 1].push_back(i);
  const Split child[2] = {best_split(d, side[0], w, y, threads), best_split(d, side[1], w, y, threads)};

  Depth2Tree t;
  t.feature[0] = root.feature;
  t.bin[0] = static_cast<std::uint8_t>(root.bin);
  double leaf_wp[4], leaf_wn[4];
  for (int s = 0; s < 2; ++s) {
    t.feature[1 + s] = child[s].feature;
    t.bin[1 + s] = static_cast<std::uint8_t>(child[s].bin);
    for (int k = 0; k < 2; ++k) leaf_wp[2 * s + k] = child[s].wp[k], leaf_wn[2 * s + k] = child[s].wn[k];
  }
  for (int k = 0; k < 3; ++k) t.threshold[k] = d.threshold(t.feature[k], t.bin[k]);

  double err = 0;
  for (int k = 0; k < 4; ++k) err += std::min(leaf_wp[k], leaf_wn[k]);
  const double total = std::accumulate(w.begin(), w.end(), 0.0);
  err /= total;
  if (kind == BoostKind::kDiscrete) {
    const double e = std::clamp(err, kMinError, 1 - kMinError);
    const double alpha = std::clamp(0.5 * std::log((1 - e) / e), -kMaxAlpha, kMaxAlpha);
    for (int k = 0; k < 4; ++k) t.leaf[k] = static_cast<float>(leaf_wp[k] >= leaf_wn[k] ? alpha : -alpha);
  } else {
    for (int k = 0; k < 4; ++k) {
      const double v = 0.5 * std::log((leaf_wp[k] / total + kRealSmoothing) / (leaf_wn[k] / total + kRealSmoothing));
      t.leaf[k] = static_cast<float>(std::clamp(v, -kMaxRealLeaf, kMaxRealLeaf));
    }
  }
  leaf_of->resize(static_cast<std::size_t>(d.samples));
  for (int s = 0; s < 2; ++s) {
    const std::uint8_t* c = d.row(t.feature[1 + s]);
    for (int i : side[s])
      (*leaf_of)[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(2 * s + (c[i] <= t.bin[1 + s] ? 0 : 1));
  }
  *error = err;
  return t;
}

}  // namespace

BoostedModel boost_trees(const QuantizedFeatures& data, const std::vector<std::int8_t>& labels,
                         const BoostOptions& options, BoostStats* stats) {
  const double t0 = monotonic_ms();
  BoostedModel model;
  model.feature_count = data.features;
  const int n = data.samples;
  int n_pos = 0;
  for (auto l : labels) n_pos += l > 0;
  const int n_neg = n - n_pos;
  std::vector<double> w(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) w[static_cast<std::size_t>(i)] = labels[i] > 0 ? 0.5 / n_pos : 0.5 / n_neg;

  Progress progress(options.progress_label, static_cast<std::size_t>(options.trees));
  std::vector<std::uint8_t> leaf_of;
  for (int t = 0; t < options.trees; ++t) {
    double err = 0;
    Depth2Tree tree = train_tree(data, w, labels, options.kind, options.threads, &leaf_of, &err);
    if (t == 0) stats->first_error = err;
    stats->last_error = err;
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const double h = tree.leaf[leaf_of[static_cast<std::size_t>(i)]];
      w[static_cast<std::size_t>(i)] *= std::exp(-labels[i] * h);
      sum += w[static_cast<std::size_t>(i)];
    }
    for (auto& v : w) v /= sum;
    model.trees.push_back(tree);
    progress.tick();
  }
  progress.done();
  stats->seconds = (monotonic_ms() - t0) / 1000.0;
  return model;
}

}  // namespace ubd::train
