// The soft-cascade kernels: scalar depth-2 against the general-depth walk and a hand-worked
// case, and every compiled ISA against the scalar reference, bit-exact, on random planes
// and trees with awkward grid widths and both contiguous and strided windows; rows wider
// than one batch of the vector kernels (simd/cascade/cascade_batch.h, simd/cascade/cascade_vector.h),
// cascades shorter than their first-tree and list stages, NaN features and thresholds, and
// the capacity contract. Complete trees of depth 3 and 4 (the packed deeper scans) against the
// general walk on random models, on every ISA, and on a real pyramid of a shipped sample image.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "engine/detect/detector.h"
#include "simd/cascade_kernels.h"
#include "simd/isa.h"
#include "tests/support/shipped_models.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

struct Scene {
  int channels = 3, height = 30, width = 50;
  int win_h = 6, win_w = 5;  // window in cells
  std::vector<float> planes;
  std::vector<CascadeDepth2Tree> trees;
  std::vector<std::uint32_t> tree_offsets;  // 3 per tree
  // The same trees in the general layout (7 nodes each).
  std::vector<std::uint32_t> offsets, children;
  std::vector<float> thresholds, values, stages;

  std::uint32_t offset_of(int c, int r, int x) const {
    return static_cast<std::uint32_t>((c * height + r) * width + x);
  }
  CascadeDepth2Model model() const {
    CascadeDepth2Model m;
    m.trees = trees.data();
    m.offsets = tree_offsets.data();
    m.tree_count = static_cast<int>(trees.size());
    return m;
  }
};

Scene make_scene(unsigned seed, int tree_count, float leaf_bias, int width = 50) {
  Scene s;
  s.width = width;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  s.planes.resize(static_cast<std::size_t>(s.channels) * s.height * s.width);
  for (float& v : s.planes) v = unit(rng);
  for (int t = 0; t < tree_count; ++t) {
    CascadeDepth2Tree tree{};
    std::uint32_t offset[3];
    for (int n = 0; n < 3; ++n) {
      const int c = static_cast<int>(rng() % s.channels), r = static_cast<int>(rng() % s.win_h),
                x = static_cast<int>(rng() % s.win_w);
      offset[n] = s.offset_of(c, r, x);
      tree.threshold[n] = unit(rng);
    }
    s.tree_offsets.insert(s.tree_offsets.end(), offset, offset + 3);
    for (float& l : tree.leaf) l = unit(rng) * 2.f - 1.f + leaf_bias;
    tree.stage_threshold = -1.f;
    s.trees.push_back(tree);
    const std::uint32_t kids[7] = {1, 3, 5, 0, 0, 0, 0};
    for (int n = 0; n < 7; ++n) {
      s.offsets.push_back(n < 3 ? offset[n] : 0);
      s.thresholds.push_back(n < 3 ? tree.threshold[n] : 0.f);
      s.children.push_back(kids[n]);
      s.values.push_back(n >= 3 ? tree.leaf[n - 3] : 0.f);
    }
    s.stages.push_back(tree.stage_threshold);
  }
  return s;
}

CascadeGrid grid_of(const Scene& s, int col_step, int cols) {
  CascadeGrid g;
  g.origin = s.planes.data();
  g.rows = s.height - s.win_h + 1;
  g.col_step = col_step;
  g.cols = cols;
  g.row_step = s.width;
  return g;
}

std::vector<CascadeHit> run(CascadeDepth2Fn fn, const Scene& s, const CascadeGrid& g) {
  std::vector<CascadeHit> hits(static_cast<std::size_t>(g.rows) * g.cols + 1);
  const int n = fn(s.model(), g, hits.data(), static_cast<int>(hits.size()));
  hits.resize(static_cast<std::size_t>(n));
  return hits;
}

void expect_same(const std::vector<CascadeHit>& a, const std::vector<CascadeHit>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].row, b[i].row) << what << " hit " << i;
    EXPECT_EQ(a[i].col, b[i].col) << what << " hit " << i;
    EXPECT_EQ(std::memcmp(&a[i].score, &b[i].score, sizeof(float)), 0)
        << what << " hit " << i << ": " << a[i].score << " vs " << b[i].score;
  }
}

TEST(CascadeScalar, HandWorkedSingleTree) {
  // Planes: channel 0 constant 0.2 except cell (0, 1) = 0.9. One tree: root tests (0,0,1) < 0.5,
  // left child tests (0,0,0) < 0.5, right child tests (0,0,0) < 0.1.
  Scene s;
  s.channels = 1;
  s.height = 2;
  s.width = 4;
  s.planes.assign(8, 0.2f);
  s.planes[1] = 0.9f;
  CascadeDepth2Tree t{};
  s.tree_offsets = {1, 0, 0};
  t.threshold[0] = 0.5f;
  t.threshold[1] = 0.5f;
  t.threshold[2] = 0.1f;
  t.leaf[0] = 3.f;   // root left, child left
  t.leaf[1] = -5.f;  // root left, child right
  t.leaf[2] = -5.f;  // root right, child left
  t.leaf[3] = 2.f;   // root right, child right
  t.stage_threshold = 0.f;
  s.trees = {t};
  CascadeGrid g;
  g.origin = s.planes.data();
  g.rows = 2;
  g.cols = 3;  // window at (r, c) reads cells (r, c) and (r, c+1)
  g.row_step = 4;
  g.col_step = 1;
  std::vector<CascadeHit> hits = run(scalar::cascade_depth2, s, g);
  // (0,0): root feature 0.9 >= .5 -> right; 0.2 >= .1 -> leaf 2.0. Others: root 0.2 < .5 -> left; 0.2 or 0.9
  // at the window origin: (0,1) origin 0.9 >= .5 -> -5 (rejected); the rest origin 0.2 -> 3.0.
  ASSERT_EQ(hits.size(), 5u);
  EXPECT_EQ(hits[0].row, 0);
  EXPECT_EQ(hits[0].col, 0);
  EXPECT_EQ(hits[0].score, 2.f);
  EXPECT_EQ(hits[1].col, 2);
  EXPECT_EQ(hits[1].score, 3.f);
  for (int i = 2; i < 5; ++i) {
    EXPECT_EQ(hits[i].row, 1);
    EXPECT_EQ(hits[i].score, 3.f);
  }
}

TEST(CascadeScalar, Depth2PathEqualsGeneralWalk) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Scene s = make_scene(seed, 80, seed % 2 ? 0.08f : 0.16f);
    for (int col_step : {1, 2}) {
      const CascadeGrid g = grid_of(s, col_step, (s.width - s.win_w) / col_step + 1);
      CascadeGeneralModel m;
      m.offsets = s.offsets.data();
      m.thresholds = s.thresholds.data();
      m.children = s.children.data();
      m.values = s.values.data();
      m.stage_thresholds = s.stages.data();
      m.tree_count = static_cast<int>(s.trees.size());
      m.nodes_per_tree = 7;
      std::vector<CascadeHit> general(static_cast<std::size_t>(g.rows) * g.cols);
      general.resize(
          static_cast<std::size_t>(scalar::cascade_general(m, g, general.data(), static_cast<int>(general.size()))));
      const std::vector<CascadeHit> fast = run(scalar::cascade_depth2, s, g);
      expect_same(fast, general, "depth2 vs general");
      EXPECT_GT(fast.size(), 0u) << "seed " << seed << ": test scene rejects everything";
      EXPECT_LT(fast.size(), static_cast<std::size_t>(g.rows) * g.cols) << "seed " << seed << ": accepts all";
    }
  }
}

TEST(CascadeScalar, CapacityLimitsWritesNotTheCount) {
  const Scene s = make_scene(3, 40, 0.5f);
  const CascadeGrid g = grid_of(s, 1, s.width - s.win_w + 1);
  const std::vector<CascadeHit> all = run(scalar::cascade_depth2, s, g);
  ASSERT_GT(all.size(), 3u);
  std::vector<CascadeHit> few(4, CascadeHit{-7, -7, -7.f});
  EXPECT_EQ(scalar::cascade_depth2(s.model(), g, few.data(), 3), static_cast<int>(all.size()));
  EXPECT_EQ(few[3].row, -7) << "wrote past capacity";
}

TEST(CascadeIsa, EveryIsaMatchesScalarBitExactly) {
  int compared = 0;
  std::size_t hits = 0, windows = 0;
  for (Isa isa : kVectorIsas) {
    if (!isa_available(isa)) continue;
    ++compared;
    const CascadeKernels& k = cascade_kernels_for(isa);
    for (unsigned seed = 10; seed < 16; ++seed) {
      const Scene s = make_scene(seed, 120, 0.02f * static_cast<float>(seed % 4));
      for (int col_step : {1, 2, 3}) {
        const int max_cols = (s.width - s.win_w) / col_step + 1;
        for (int cols : {1, 3, 4, 7, 8, 9, 15, 16, 17, max_cols}) {
          if (cols > max_cols) continue;
          const CascadeGrid g = grid_of(s, col_step, cols);
          const std::vector<CascadeHit> reference = run(scalar::cascade_depth2, s, g);
          expect_same(run(k.depth2, s, g), reference, isa_name(isa));
          hits += reference.size();
          windows += static_cast<std::size_t>(g.rows) * g.cols;
        }
      }
    }
  }
  if (compared == 0) GTEST_SKIP() << "no SIMD ISA compiled in / available: scalar only";
  // The scenes must exercise both outcomes (and so lanes that die at different trees).
  EXPECT_GT(hits, windows / 20) << hits << " of " << windows;
  EXPECT_LT(hits, windows / 2) << hits << " of " << windows;
  std::printf("[cascade] %zu of %zu random windows survive\n", hits, windows);
}

struct Outcome {
  std::size_t hits = 0, windows = 0;
};

// Every compiled vector ISA's kernel against the scalar one on `s` (full-width grids with
// each column step); returns the scalar hits and windows, for checking that a scene
// exercises both outcomes.
Outcome expect_every_isa_matches(const Scene& s, std::initializer_list<int> col_steps, const char* what) {
  Outcome o;
  for (int col_step : col_steps) {
    const CascadeGrid g = grid_of(s, col_step, (s.width - s.win_w) / col_step + 1);
    const std::vector<CascadeHit> reference = run(scalar::cascade_depth2, s, g);
    o.hits += reference.size();
    o.windows += static_cast<std::size_t>(g.rows) * g.cols;
    for (Isa isa : kVectorIsas)
      if (isa_available(isa))
        expect_same(run(cascade_kernels_for(isa).depth2, s, g), reference,
                    (std::string(isa_name(isa)) + " " + what).c_str());
  }
  return o;
}

void expect_both_outcomes(const Outcome& o, const char* what) {
  EXPECT_GT(o.hits, 0u) << what << ": the scene rejects every window";
  EXPECT_LT(o.hits, o.windows) << what << ": the scene accepts every window";
}

TEST(CascadeIsa, RowsWiderThanOneBatch) {
  // 1300 cells: a row of 1296 windows is split into segments, and batches end mid-row.
  // 1034 cells: 1030 windows, the last segment (6) narrower than a vector, so its vector of
  // adjacent windows reaches back into the previous segment.
  for (unsigned seed = 20; seed < 23; ++seed) {
    for (int width : {1300, 1034}) {
      const Scene s = make_scene(seed, 60, 0.04f * static_cast<float>(seed - 20), width);
      expect_both_outcomes(expect_every_isa_matches(s, {1, 2, 3}, "wide"), "wide");
    }
  }
}

TEST(CascadeIsa, CascadesShorterThanTheVectorStages) {
  // Fewer trees than the first-tree stage (3) and the list stage (16), and just past them;
  // 0 trees passes every window with score 0.
  for (int trees : {0, 1, 2, 3, 4, 15, 16, 17}) {
    Scene s = make_scene(30 + static_cast<unsigned>(trees), trees, 0.1f);
    for (CascadeDepth2Tree& t : s.trees) t.stage_threshold = -0.2f;  // short cascades reject early too
    const Outcome o = expect_every_isa_matches(s, {1, 2}, "short cascade");
    if (trees == 0) EXPECT_EQ(o.hits, o.windows);
    else if (trees >= 3) expect_both_outcomes(o, "short cascade");
  }
}

TEST(CascadeIsa, VaryingStageThresholdsAndNaN) {
  // Stage thresholds that change per tree (a window may die late after living long), NaN
  // features (every comparison with NaN is false: go right) and a NaN stage threshold (never
  // rejects); scores must still agree bit for bit.
  for (unsigned seed = 40; seed < 44; ++seed) {
    Scene s = make_scene(seed, 90, 0.1f);
    std::mt19937 rng(seed);
    for (std::size_t t = 0; t < s.trees.size(); ++t)
      s.trees[t].stage_threshold = -2.f + 1.5f * std::uniform_real_distribution<float>(0.f, 1.f)(rng);
    s.trees[5].stage_threshold = std::numeric_limits<float>::quiet_NaN();
    for (std::size_t i = 0; i < s.planes.size(); i += 7 + seed) s.planes[i] = std::numeric_limits<float>::quiet_NaN();
    expect_both_outcomes(expect_every_isa_matches(s, {1, 2, 3}, "NaN / varying stages"), "NaN / varying stages");
  }
}

TEST(CascadeIsa, CapacityLimitsWritesNotTheCount) {
  const Scene s = make_scene(3, 40, 0.5f);
  const CascadeGrid g = grid_of(s, 1, s.width - s.win_w + 1);
  const std::vector<CascadeHit> all = run(scalar::cascade_depth2, s, g);
  ASSERT_GT(all.size(), 3u);
  for (Isa isa : kVectorIsas) {
    if (!isa_available(isa)) continue;
    std::vector<CascadeHit> few(4, CascadeHit{-7, -7, -7.f});
    EXPECT_EQ(cascade_kernels_for(isa).depth2(s.model(), g, few.data(), 3), static_cast<int>(all.size()))
        << isa_name(isa);
    EXPECT_EQ(few[3].row, -7) << isa_name(isa) << " wrote past capacity";
    for (int i = 0; i < 3; ++i) EXPECT_EQ(few[i].col, all[static_cast<std::size_t>(i)].col) << isa_name(isa);
  }
}

// Complete trees of depth D = 3, 4 ------------------------------------------------------------

// A cascade of complete depth-D trees in both layouts: packed (the fast path's CascadeTree and
// its 2^D - 1 split offsets per tree) and the blob's (heap order, 2^(D+1) - 1 nodes per tree,
// children 2n + 1), walked by the general reference. `origin` is the planes' first float.
template <int D>
struct DeepScene {
  static constexpr int kSplits = CascadeTree<D>::kSplits;
  static constexpr int kNodes = 2 * kSplits + 1;
  std::vector<float> planes;
  std::vector<CascadeTree<D>> trees;
  std::vector<std::uint32_t> tree_offsets, offsets, children;
  std::vector<float> thresholds, values;
  mutable std::vector<float> stages;

  void add_tree(const CascadeTree<D>& tree, const std::uint32_t* split_offsets) {
    trees.push_back(tree);
    tree_offsets.insert(tree_offsets.end(), split_offsets, split_offsets + kSplits);
    for (int n = 0; n < kNodes; ++n) {
      const bool split = n < kSplits;
      offsets.push_back(split ? split_offsets[n] : 0);
      thresholds.push_back(split ? tree.threshold[n] : 0.f);
      children.push_back(split ? static_cast<std::uint32_t>(2 * n + 1) : 0);
      values.push_back(split ? 0.f : tree.leaf[n - kSplits]);
    }
  }
  CascadePackedModel<D> packed() const { return CascadePackedModel<D>{trees.data(), tree_offsets.data(), count()}; }
  CascadeGeneralModel general() const {
    stages.clear();
    for (const CascadeTree<D>& t : trees) stages.push_back(t.stage_threshold);
    CascadeGeneralModel m;
    m.offsets = offsets.data();
    m.thresholds = thresholds.data();
    m.children = children.data();
    m.values = values.data();
    m.stage_thresholds = stages.data();
    m.tree_count = count();
    m.nodes_per_tree = kNodes;
    return m;
  }
  int count() const { return static_cast<int>(trees.size()); }
};

// Random depth-D trees over random planes of Scene's shape (3 channels, 30 rows, 6 x 5 windows).
template <int D>
DeepScene<D> make_deep_scene(unsigned seed, int tree_count, float leaf_bias, int width = 50) {
  const Scene shape;
  DeepScene<D> s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  s.planes.resize(static_cast<std::size_t>(shape.channels) * shape.height * width);
  for (float& v : s.planes) v = unit(rng);
  for (int t = 0; t < tree_count; ++t) {
    CascadeTree<D> tree{};
    std::uint32_t offset[CascadeTree<D>::kSplits];
    for (int n = 0; n < CascadeTree<D>::kSplits; ++n) {
      const int c = static_cast<int>(rng() % shape.channels), r = static_cast<int>(rng() % shape.win_h),
                x = static_cast<int>(rng() % shape.win_w);
      offset[n] = static_cast<std::uint32_t>((c * shape.height + r) * width + x);
      tree.threshold[n] = unit(rng);
    }
    for (float& l : tree.leaf) l = unit(rng) * 2.f - 1.f + leaf_bias;
    tree.stage_threshold = -1.f;
    s.add_tree(tree, offset);
  }
  return s;
}

template <int D>
CascadeGrid deep_grid(const DeepScene<D>& s, int col_step, int cols) {
  const Scene shape;
  const int width = static_cast<int>(s.planes.size()) / (shape.channels * shape.height);
  CascadeGrid g;
  g.origin = s.planes.data();
  g.rows = shape.height - shape.win_h + 1;
  g.col_step = col_step;
  g.cols = cols;
  g.row_step = width;
  return g;
}

template <int D>
int deep_max_cols(const DeepScene<D>& s, int col_step) {
  const Scene shape;
  const int width = static_cast<int>(s.planes.size()) / (shape.channels * shape.height);
  return (width - shape.win_w) / col_step + 1;
}

template <int D>
CascadePackedFn<D> packed_kernel(const CascadeKernels& k) {
  if constexpr (D == 3) return k.depth3;
  else return k.depth4;
}

template <int D>
std::vector<CascadeHit> run_packed(CascadePackedFn<D> fn, const CascadePackedModel<D>& m, const CascadeGrid& g) {
  std::vector<CascadeHit> hits(static_cast<std::size_t>(g.rows) * g.cols + 1);
  hits.resize(static_cast<std::size_t>(fn(m, g, hits.data(), static_cast<int>(hits.size()))));
  return hits;
}

std::vector<CascadeHit> run_general(const CascadeGeneralModel& m, const CascadeGrid& g) {
  std::vector<CascadeHit> hits(static_cast<std::size_t>(g.rows) * g.cols + 1);
  hits.resize(static_cast<std::size_t>(scalar::cascade_general(m, g, hits.data(), static_cast<int>(hits.size()))));
  return hits;
}

// The scalar packed scan and every compiled vector ISA's against the general walk on one grid.
template <int D>
Outcome expect_packed_matches_general(const CascadePackedModel<D>& packed, const CascadeGeneralModel& general,
                                      const CascadeGrid& g, const std::string& what) {
  const std::vector<CascadeHit> reference = run_general(general, g);
  expect_same(run_packed<D>(packed_kernel<D>(cascade_kernels_for(Isa::Scalar)), packed, g), reference,
              (what + " scalar depth " + std::to_string(D)).c_str());
  for (Isa isa : kVectorIsas)
    if (isa_available(isa))
      expect_same(run_packed<D>(packed_kernel<D>(cascade_kernels_for(isa)), packed, g), reference,
                  (what + " " + isa_name(isa) + " depth " + std::to_string(D)).c_str());
  Outcome o;
  o.hits = reference.size();
  o.windows = static_cast<std::size_t>(g.rows) * g.cols;
  return o;
}

template <int D>
Outcome expect_deep_matches(const DeepScene<D>& s, std::initializer_list<int> col_steps, const std::string& what) {
  Outcome o;
  for (int col_step : col_steps) {
    const Outcome one = expect_packed_matches_general<D>(s.packed(), s.general(),
                                                         deep_grid(s, col_step, deep_max_cols(s, col_step)), what);
    o.hits += one.hits;
    o.windows += one.windows;
  }
  return o;
}

// The depth-3 and depth-4 scans, each test run for both.
template <int D>
struct Depth {
  static constexpr int kDepth = D;
};
template <class>
class CascadeDeep : public ::testing::Test {};
using DeepDepths = ::testing::Types<Depth<3>, Depth<4>>;
TYPED_TEST_SUITE(CascadeDeep, DeepDepths);

TYPED_TEST(CascadeDeep, RandomGridsMatchTheGeneralWalkOnEveryIsa) {
  constexpr int D = TypeParam::kDepth;
  Outcome total;
  for (unsigned seed = 50; seed < 56; ++seed) {
    const DeepScene<D> s = make_deep_scene<D>(seed, 120, 0.02f * static_cast<float>(seed % 4));
    for (int col_step : {1, 2, 3}) {
      const int max_cols = deep_max_cols(s, col_step);
      // Rows narrower than a vector of every ISA, just around 4, 8 and 16 lanes, and full.
      for (int cols : {1, 3, 4, 7, 8, 9, 15, 16, 17, max_cols}) {
        if (cols > max_cols) continue;
        const Outcome o = expect_packed_matches_general<D>(s.packed(), s.general(), deep_grid(s, col_step, cols),
                                                           "random seed " + std::to_string(seed));
        total.hits += o.hits;
        total.windows += o.windows;
      }
    }
  }
  EXPECT_GT(total.hits, total.windows / 20) << total.hits << " of " << total.windows;
  EXPECT_LT(total.hits, total.windows / 2) << total.hits << " of " << total.windows;
  std::printf("[cascade depth %d] %zu of %zu random windows survive\n", D, total.hits, total.windows);
}

TYPED_TEST(CascadeDeep, RowsWiderThanOneBatch) {
  constexpr int D = TypeParam::kDepth;
  // As for depth 2: rows split into batch segments, a last segment narrower than a vector.
  for (unsigned seed = 60; seed < 62; ++seed)
    for (int width : {1300, 1034}) {
      const DeepScene<D> s = make_deep_scene<D>(seed, 60, 0.04f * static_cast<float>(seed - 60), width);
      expect_both_outcomes(expect_deep_matches(s, {1, 2, 3}, "wide"), "wide");
    }
}

TYPED_TEST(CascadeDeep, ShortCascadesVaryingStagesAndNaN) {
  constexpr int D = TypeParam::kDepth;
  for (int trees : {0, 1, 2, 3, 15, 16, 17}) {
    DeepScene<D> s = make_deep_scene<D>(70 + static_cast<unsigned>(trees), trees, 0.1f);
    for (CascadeTree<D>& t : s.trees) t.stage_threshold = -0.2f;
    const Outcome o = expect_deep_matches(s, {1, 2}, "short cascade");
    if (trees == 0) EXPECT_EQ(o.hits, o.windows);
    else if (trees >= 3) expect_both_outcomes(o, "short cascade");
  }
  for (unsigned seed = 80; seed < 83; ++seed) {
    DeepScene<D> s = make_deep_scene<D>(seed, 90, 0.1f);
    std::mt19937 rng(seed);
    for (CascadeTree<D>& t : s.trees) t.stage_threshold = -2.f + 1.5f * std::uniform_real_distribution<float>()(rng);
    s.trees[5].stage_threshold = std::numeric_limits<float>::quiet_NaN();
    for (std::size_t i = 0; i < s.planes.size(); i += 7 + seed) s.planes[i] = std::numeric_limits<float>::quiet_NaN();
    expect_both_outcomes(expect_deep_matches(s, {1, 2, 3}, "NaN / varying stages"), "NaN / varying stages");
  }
}

TYPED_TEST(CascadeDeep, AllWindowsOrNoneSurvive) {
  constexpr int D = TypeParam::kDepth;
  DeepScene<D> s = make_deep_scene<D>(90, 40, 0.f);
  for (CascadeTree<D>& t : s.trees) t.stage_threshold = -1e30f;
  Outcome o = expect_deep_matches(s, {1, 2}, "all survive");
  EXPECT_EQ(o.hits, o.windows);
  // Every window lives to the last tree, which rejects them all: the last-tree stage runs full.
  s.trees.back().stage_threshold = 1e30f;
  o = expect_deep_matches(s, {1, 2}, "none survive the last tree");
  EXPECT_EQ(o.hits, 0u);
  for (CascadeTree<D>& t : s.trees) t.stage_threshold = 1e30f;
  o = expect_deep_matches(s, {1, 2}, "none survive the first tree");
  EXPECT_EQ(o.hits, 0u);
}

TYPED_TEST(CascadeDeep, CapacitySmallerThanTheHitCount) {
  constexpr int D = TypeParam::kDepth;
  DeepScene<D> s = make_deep_scene<D>(91, 30, 0.f);
  for (CascadeTree<D>& t : s.trees) t.stage_threshold = -1e30f;
  const CascadeGrid g = deep_grid(s, 1, deep_max_cols(s, 1));
  const std::vector<CascadeHit> all = run_general(s.general(), g);
  ASSERT_EQ(all.size(), static_cast<std::size_t>(g.rows) * g.cols);
  for (Isa isa : kAllIsas) {
    if (!isa_available(isa)) continue;
    std::vector<CascadeHit> few(4, CascadeHit{-7, -7, -7.f});
    EXPECT_EQ(packed_kernel<D>(cascade_kernels_for(isa))(s.packed(), g, few.data(), 3), static_cast<int>(all.size()))
        << isa_name(isa);
    EXPECT_EQ(few[3].row, -7) << isa_name(isa) << " wrote past capacity";
    for (int i = 0; i < 3; ++i) EXPECT_EQ(few[i].col, all[static_cast<std::size_t>(i)].col) << isa_name(isa);
  }
}

// A depth-3 cascade on the real pyramid of the shipped sample image (golden/test640x480.ppm, the
// shipped default detector's channels): features at random cells of the default member's
// window, each threshold the value of its feature in a random window of the level, so splits
// cut real channel statistics (correlated, repeated and zero padding values) the way trained
// ones do. Packed scans of every ISA against the general walk on every level, contiguous and
// strided windows.
TEST(CascadeDeepReal, RealPyramidOfASampleImage) {
  test::ShippedModels shipped;
  ASSERT_TRUE(test::open_shipped_models(&shipped));
  test::RgbImage image;
  ASSERT_TRUE(test::read_ppm(test::data_path("golden/test640x480.ppm"), &image));
  std::vector<std::uint8_t> arena(Detector::arena_bytes(shipped.detector, image.width, image.height));
  Detector detector;
  ASSERT_EQ(detector.init(shipped.detector, image.width, image.height, arena.data(), arena.size()), Status::kOk);
  Detections found;
  ASSERT_EQ(detector.detect(image.view(), &found), Status::kOk);
  const CascadeModel& member = shipped.detector.member(0);
  const int win_h = member.window_cells_h(), win_w = member.window_cells_w();
  const int channels = member.channel_config().channel_count();
  constexpr int kSplits = CascadeDepth3Tree::kSplits;
  std::mt19937 rng(2024);
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  Outcome total;
  for (int i = 0; i < detector.pyramid().level_count(); ++i) {
    const ConstChannelPlanes& planes = detector.pyramid().level(i).channels;
    const int rows = planes.height - win_h + 1, cols = planes.width - win_w + 1;
    if (rows <= 0 || cols <= 0) continue;
    DeepScene<3> s;
    for (int t = 0; t < 200; ++t) {
      CascadeDepth3Tree tree{};
      std::uint32_t offset[kSplits];
      const int wr = static_cast<int>(rng() % rows), wc = static_cast<int>(rng() % cols);
      for (int n = 0; n < kSplits; ++n) {
        const int c = static_cast<int>(rng() % channels), r = static_cast<int>(rng() % win_h),
                  x = static_cast<int>(rng() % win_w);
        offset[n] = static_cast<std::uint32_t>(c * planes.channel_stride +
                                               static_cast<std::size_t>(r) * planes.row_stride + x);
        tree.threshold[n] = planes.at(c, wr + r, wc + x);
      }
      for (float& l : tree.leaf) l = unit(rng) * 2.f - 1.f - 0.02f;
      tree.stage_threshold = -1.f;
      s.add_tree(tree, offset);
    }
    for (int col_step : {1, 2}) {
      CascadeGrid g;
      g.origin = planes.data;
      g.rows = rows;
      g.cols = (cols - 1) / col_step + 1;
      g.row_step = planes.row_stride;
      g.col_step = col_step;
      const Outcome o = expect_packed_matches_general<3>(s.packed(), s.general(), g, "level " + std::to_string(i));
      total.hits += o.hits;
      total.windows += o.windows;
    }
  }
  expect_both_outcomes(total, "real pyramid");
  std::printf("[cascade depth 3, real pyramid] %zu of %zu windows survive\n", total.hits, total.windows);
}

}  // namespace
}  // namespace ubd
