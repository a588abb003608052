// Quantisation, tree boosting (depth 2, and the other depths), export of the trees in the blob's
// layout, and soft-cascade calibration on synthetic data whose answer is known by construction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "engine/detect/cascade_model.h"
#include "models/trainer/adaboost.h"
#include "models/trainer/blob_cascade.h"
#include "models/trainer/cascade_calibration.h"
#include "models/trainer/detector_export.h"
#include "models/trainer/quantized_features.h"
#include "models/trainer/window_geometry.h"

namespace ubd::train {
namespace {

constexpr int kFeatures = 12;

// Positives have feature 3 around +1 and feature 7 around +0.5, negatives both around 0; the
// other features are pure noise. Sample-major.
void synthetic(int n, std::uint64_t seed, std::vector<float>* x, std::vector<std::int8_t>* y) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> noise(0.f, 0.4f);
  x->assign(static_cast<std::size_t>(n) * kFeatures, 0.f);
  y->assign(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    const bool pos = i % 3 == 0;
    (*y)[static_cast<std::size_t>(i)] = pos ? 1 : -1;
    for (int f = 0; f < kFeatures; ++f) (*x)[static_cast<std::size_t>(i) * kFeatures + f] = noise(rng);
    if (pos) {
      (*x)[static_cast<std::size_t>(i) * kFeatures + 3] += 1.0f;
      (*x)[static_cast<std::size_t>(i) * kFeatures + 7] += 0.5f;
    }
  }
}

TEST(Quantisation, BinSplitEqualsFloatThreshold) {
  std::vector<float> x;
  std::vector<std::int8_t> y;
  synthetic(3000, 7, &x, &y);
  const QuantizedFeatures q = quantize_features(x, 3000, kFeatures, 2);
  // "bin <= b" and "x < threshold(b)" must agree (the trainer trains on the first, the
  // detector runs the second). Float rounding could flip a value lying on a bin edge; allow
  // one in 10^4 comparisons, far below anything that would change a tree.
  int disagree = 0, total = 0;
  for (int f = 0; f < kFeatures; ++f)
    for (int b = 0; b < 255; b += 17)
      for (int i = 0; i < 3000; ++i, ++total)
        disagree += (q.row(f)[i] <= b) != (x[static_cast<std::size_t>(i) * kFeatures + f] < q.threshold(f, b));
  EXPECT_LE(disagree, total / 10000);
  // Extremes land in the first and last bins.
  for (int f = 0; f < kFeatures; ++f) {
    const auto [lo, hi] = std::minmax_element(q.row(f), q.row(f) + 3000);
    EXPECT_EQ(*lo, 0);
    EXPECT_EQ(*hi, 255);
  }
}

double training_error(const BoostedModel& m, const std::vector<float>& x, const std::vector<std::int8_t>& y) {
  int wrong = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    float h = 0;
    for (const auto& t : m.trees) h += t.leaf[leaf_index(t, x.data() + i * kFeatures)];
    wrong += (h > 0) != (y[i] > 0);
  }
  return static_cast<double>(wrong) / y.size();
}

TEST(Boosting, FindsTheInformativeFeaturesAndFitsTheData) {
  std::vector<float> x;
  std::vector<std::int8_t> y;
  synthetic(3000, 11, &x, &y);
  const QuantizedFeatures q = quantize_features(x, 3000, kFeatures, 2);
  for (BoostKind kind : {BoostKind::kDiscrete, BoostKind::kReal}) {
    BoostOptions o;
    o.trees = 30;
    o.kind = kind;
    o.threads = 2;
    BoostStats stats;
    const BoostedModel m = boost_trees(q, y, o, &stats);
    ASSERT_EQ(m.trees.size(), 30u);
    EXPECT_EQ(m.trees[0].feature[0], 3);  // the strongest feature makes the first root split
    // Bayes error of this mixture is about 6% (two Gaussians 1.1 sigma apart per class);
    // boosting must get close to it on the training data.
    EXPECT_LT(training_error(m, x, y), 0.10);
    EXPECT_LT(stats.first_error, 0.5);
    if (kind == BoostKind::kDiscrete) {  // braces: EXPECT_* expands to an if/else
      for (const auto& t : m.trees)
        for (int k = 0; k < t.leaves(); ++k) EXPECT_FLOAT_EQ(std::abs(t.leaf[k]), std::abs(t.leaf[0]));  // +-alpha
    }
  }
}

TEST(Boosting, SameTreesForAnyThreadCount) {
  std::vector<float> x;
  std::vector<std::int8_t> y;
  synthetic(2000, 5, &x, &y);
  const QuantizedFeatures q1 = quantize_features(x, 2000, kFeatures, 1);
  const QuantizedFeatures q3 = quantize_features(x, 2000, kFeatures, 3);
  ASSERT_EQ(q1.bins, q3.bins);
  BoostOptions o;
  o.trees = 12;
  BoostStats s;
  o.threads = 1;
  const BoostedModel a = boost_trees(q1, y, o, &s);
  o.threads = 3;
  const BoostedModel b = boost_trees(q3, y, o, &s);
  ASSERT_EQ(a.trees.size(), b.trees.size());
  for (std::size_t t = 0; t < a.trees.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(a.trees[t].feature[k], b.trees[t].feature[k]);
      EXPECT_EQ(a.trees[t].threshold[k], b.trees[t].threshold[k]);
      EXPECT_EQ(a.trees[t].leaf[k], b.trees[t].leaf[k]);
    }
}

// Labels by the sign of x0 * x1 * x2 (three-way parity) over features that are otherwise noise:
// no sum of functions of two features each predicts it better than chance, so depth-2 trees
// cannot learn it while depth-3 trees can.
void parity(int n, int features, std::uint64_t seed, std::vector<float>* x, std::vector<std::int8_t>* y) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> g(0.f, 1.f);
  x->assign(static_cast<std::size_t>(n) * features, 0.f);
  y->assign(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    float* row = x->data() + static_cast<std::size_t>(i) * features;
    for (int f = 0; f < features; ++f) row[f] = g(rng);
    (*y)[static_cast<std::size_t>(i)] = row[0] * row[1] * row[2] > 0 ? 1 : -1;
  }
}

BoostedModel real_boost(const QuantizedFeatures& q, const std::vector<std::int8_t>& y, int trees, int depth) {
  BoostOptions o;
  o.trees = trees;
  o.kind = BoostKind::kReal;
  o.tree_depth = depth;
  BoostStats stats;
  return boost_trees(q, y, o, &stats);
}

TEST(TreeDepth, ThreeLevelsLearnWhatTwoCannot) {
  std::vector<float> x, xt;
  std::vector<std::int8_t> y, yt;
  parity(4000, kFeatures, 21, &x, &y);
  parity(4000, kFeatures, 22, &xt, &yt);  // held out
  const QuantizedFeatures q = quantize_features(x, 4000, kFeatures, 2);
  double held_out_error[5] = {};
  for (int depth : {2, 3}) {
    const BoostedModel m = real_boost(q, y, 64, depth);
    ASSERT_EQ(m.trees.size(), 64u);
    for (const BoostedTree& t : m.trees) ASSERT_EQ(t.depth, depth);
    held_out_error[depth] = training_error(m, xt, yt);
  }
  EXPECT_GT(held_out_error[2], 0.35) << "depth 2 should be near chance on three-way parity";
  EXPECT_LT(held_out_error[3], 0.15) << "depth 3 should learn it";
}

// Every depth exports to the blob's layout (node n's children 2n+1 and 2n+2, leaves after the
// splits), the engine's model reader accepts it, and the engine's walk of the blob gives the
// trainer's scores tree by tree. Depth 2 keeps the engine's fast-path flag.
TEST(TreeDepth, ExportedTreesScoreAsTheTrainerScores) {
  const WindowGeometry g = window_geometry(WindowShape::kUpperBody);
  const ChannelConfig ch;
  const int features = ch.channel_count() * g.cells_h() * g.cells_w();
  constexpr int kSamples = 600;
  std::vector<float> x;
  std::vector<std::int8_t> y;
  parity(kSamples, features, 31, &x, &y);
  const QuantizedFeatures q = quantize_features(x, kSamples, features, 2);
  for (int depth = 1; depth <= kMaxTreeDepth; ++depth) {
    SCOPED_TRACE("depth " + std::to_string(depth));
    const BoostedModel m = real_boost(q, y, 8, depth);
    std::string error;
    std::vector<std::uint8_t> blob = build_detector_blob(export_detector(m, ch, g), &error);
    ASSERT_FALSE(blob.empty()) << error;
    CascadeModel view;
    ASSERT_EQ(view.open(blob.data(), blob.size()), Status::kOk) << view.error();
    EXPECT_EQ(view.nodes_per_tree(), (2 << depth) - 1);
    EXPECT_EQ(view.params().tree_depth, depth == 2 ? 2 : 0);
    const BlobCascadeTraces traces(view, g, x);
    ASSERT_EQ(traces.samples(), static_cast<std::size_t>(kSamples));
    std::vector<float> running(m.trees.size());
    for (int i = 0; i < kSamples; ++i) {
      traces.trace(static_cast<std::size_t>(i), running.data());
      float h = 0;
      for (std::size_t t = 0; t < m.trees.size(); ++t) {
        h += m.trees[t].leaf[leaf_index(m.trees[t], x.data() + static_cast<std::size_t>(i) * features)];
        ASSERT_EQ(running[t], h) << "sample " << i << " tree " << t;
      }
    }
  }
}

TEST(Calibration, KeepsTheRequestedShareOfPositives) {
  std::vector<float> x;
  std::vector<std::int8_t> y;
  synthetic(3000, 13, &x, &y);
  const QuantizedFeatures q = quantize_features(x, 3000, kFeatures, 2);
  BoostOptions o;
  o.trees = 20;
  BoostStats s;
  BoostedModel m = boost_trees(q, y, o, &s);
  std::vector<float> pos;
  for (std::size_t i = 0; i < y.size(); ++i)
    if (y[i] > 0) pos.insert(pos.end(), x.begin() + i * kFeatures, x.begin() + (i + 1) * kFeatures);
  const CalibrationResult c = calibrate_cascade(&m, pos, 0.02, 2);
  EXPECT_LE(c.positive_rejection, 0.02);
  ASSERT_EQ(m.stage_thresholds.size(), m.trees.size());
  for (float t : m.stage_thresholds) EXPECT_LE(t, -1.0f);  // never stricter than the toolbox
  EXPECT_EQ(c.lowest_threshold, *std::min_element(m.stage_thresholds.begin(), m.stage_thresholds.end()));
  // Counted independently through the cascade itself.
  int rejected = 0;
  const int n = static_cast<int>(pos.size() / kFeatures);
  for (int i = 0; i < n; ++i) {
    bool r = false;
    m.score(pos.data() + static_cast<std::size_t>(i) * kFeatures, &r);
    rejected += r;
  }
  EXPECT_LE(rejected, static_cast<int>(0.02 * n));
}

}  // namespace
}  // namespace ubd::train
