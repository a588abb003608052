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

// Trains one complete tree of `depth` levels, one split per node chosen on the samples that reach
// it (level order, as the blob stores them); fills each sample's leaf index for the weight update.
BoostedTree train_tree(const QuantizedFeatures& d, const std::vector<double>& w, const std::vector<std::int8_t>& y,
                       BoostKind kind, int depth, int threads, std::vector<std::uint8_t>* leaf_of, double* error) {
  BoostedTree t;
  t.depth = depth;
  const int splits = t.splits();
  std::vector<std::vector<int>> reach(static_cast<std::size_t>(2 * splits + 1));  // samples at each node
  reach[0].resize(static_cast<std::size_t>(d.samples));
  std::iota(reach[0].begin(), reach[0].end(), 0);
  std::vector<double> leaf_wp(static_cast<std::size_t>(t.leaves())), leaf_wn(leaf_wp.size());
  for (int n = 0; n < splits; ++n) {
    const std::vector<int>& here = reach[static_cast<std::size_t>(n)];
    const Split split = best_split(d, here, w, y, threads);
    t.feature[n] = split.feature;
    t.bin[n] = static_cast<std::uint8_t>(split.bin);
    t.threshold[n] = d.threshold(split.feature, split.bin);
    const std::uint8_t* r = d.row(split.feature);
    for (int i : here) reach[static_cast<std::size_t>(2 * n + (r[i] <= split.bin ? 1 : 2))].push_back(i);
    if (2 * n + 1 >= splits) {  // children are leaves: their weights are the split's two sides
      for (int k = 0; k < 2; ++k) {
        leaf_wp[static_cast<std::size_t>(2 * n + 1 + k - splits)] = split.wp[k];
        leaf_wn[static_cast<std::size_t>(2 * n + 1 + k - splits)] = split.wn[k];
      }
    }
  }

  double err = 0;
  for (int k = 0; k < t.leaves(); ++k)
    err += std::min(leaf_wp[static_cast<std::size_t>(k)], leaf_wn[static_cast<std::size_t>(k)]);
  const double total = std::accumulate(w.begin(), w.end(), 0.0);
  err /= total;
  if (kind == BoostKind::kDiscrete) {
    const double e = std::clamp(err, kMinError, 1 - kMinError);
    const double alpha = std::clamp(0.5 * std::log((1 - e) / e), -kMaxAlpha, kMaxAlpha);
    for (int k = 0; k < t.leaves(); ++k)
      t.leaf[k] = static_cast<float>(
          leaf_wp[static_cast<std::size_t>(k)] >= leaf_wn[static_cast<std::size_t>(k)] ? alpha : -alpha);
  } else {
    for (int k = 0; k < t.leaves(); ++k) {
      const double v = 0.5 * std::log((leaf_wp[static_cast<std::size_t>(k)] / total + kRealSmoothing) /
                                      (leaf_wn[static_cast<std::size_t>(k)] / total + kRealSmoothing));
      t.leaf[k] = static_cast<float>(std::clamp(v, -kMaxRealLeaf, kMaxRealLeaf));
    }
  }
  leaf_of->resize(static_cast<std::size_t>(d.samples));
  for (int k = 0; k < t.leaves(); ++k)
    for (int i : reach[static_cast<std::size_t>(splits + k)])
      (*leaf_of)[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(k);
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
    BoostedTree tree = train_tree(data, w, labels, options.kind, options.tree_depth, options.threads, &leaf_of, &err);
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
