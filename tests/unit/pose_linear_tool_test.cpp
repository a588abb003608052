// The linear pose classifier (solver kPoseSolverLinear): the class-balanced ridge trainer, its
// blob, the engine's scores on every ISA against the scalar table and the offline scores,
// classification without heap allocation, and the refusal of inconsistent linear blobs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "engine/blob/blob_format.h"
#include "engine/pose/pose_classifier.h"
#include "models/format/blob_writer.h"
#include "models/pose/linear_classifier.h"
#include "models/pose/pose_blob_export.h"
#include "simd/linalg_kernels.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/isa_under_test.h"

namespace ubd {
namespace {

// Features of random 64x64 crops; labels imbalanced (class k gets 4 + 3k columns) and made
// learnable by adding a class-specific direction.
struct Data {
  Eigen::MatrixXf f;
  std::vector<int> labels;
  std::vector<std::size_t> all;
};

Data make_data(const PoseFeatureSpec& spec, unsigned seed) {
  std::vector<std::uint8_t> buf(PoseFeatureExtractor::arena_bytes(spec));
  Arena arena(buf.data(), buf.size());
  PoseFeatureExtractor fx;
  EXPECT_EQ(fx.init(spec, arena), Status::kOk);
  std::mt19937 rng(seed);
  Data d;
  int n = 0;
  for (int k = 0; k < kPoseClassCount; ++k) n += 4 + 3 * k;
  d.f.resize(fx.dims(), n);
  std::vector<std::uint8_t> crop(64 * 64);
  int j = 0;
  for (int k = 0; k < kPoseClassCount; ++k)
    for (int i = 0; i < 4 + 3 * k; ++i, ++j) {
      for (auto& p : crop) p = static_cast<std::uint8_t>(rng() & 255);
      // A bright block whose place depends on the class.
      for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) crop[(8 * (k / 4) + y + 16) * 64 + 8 * (k % 4) + x + 8] = 255;
      EXPECT_EQ(fx.compute_from_crop(crop.data(), d.f.col(j).data()), Status::kOk);
      d.labels.push_back(k);
      d.all.push_back(static_cast<std::size_t>(j));
    }
  return d;
}

TEST(PoseLinear, BalancedRidgeLearnsAndFoldsByMomentsMatchDirectTraining) {
  const PoseFeatureSpec spec{PoseFeatureKind::kGmHog, false};
  const Data d = make_data(spec, 1);
  const pose::LinearModel m = pose::train_balanced_ridge(d.f, d.labels, d.all, {0.01}).front();
  ASSERT_EQ(m.weights.rows(), kPoseClassCount);
  ASSERT_EQ(m.weights.cols(), d.f.rows());
  const Eigen::MatrixXf s = pose::linear_scores(m, d.f);
  int correct = 0;
  for (Eigen::Index j = 0; j < s.cols(); ++j) {
    Eigen::Index best;
    s.col(j).maxCoeff(&best);
    correct += best == d.labels[static_cast<std::size_t>(j)];
  }
  EXPECT_GE(correct, s.cols() * 9 / 10) << "training accuracy";

  // "All minus held-out" moments give the same model as training on the kept columns.
  std::vector<std::size_t> kept, held;
  for (std::size_t i : d.all) (i % 3 == 0 ? held : kept).push_back(i);
  const pose::ClassMoments all = pose::class_moments(d.f, d.labels, d.all);
  const pose::LinearModel by_moments =
      pose::solve_balanced_ridge(pose::subtract_moments(all, pose::class_moments(d.f, d.labels, held)), {0.1}).front();
  const pose::LinearModel direct = pose::train_balanced_ridge(d.f, d.labels, kept, {0.1}).front();
  EXPECT_LT((by_moments.weights - direct.weights).cwiseAbs().maxCoeff(), 1e-3f);
  EXPECT_LT((by_moments.bias - direct.bias).cwiseAbs().maxCoeff(), 1e-3f);
}

std::vector<std::uint8_t> linear_blob(const PoseFeatureSpec& spec, bool mirror, pose::LinearModel* out = nullptr) {
  const Data d = make_data(spec, 2);
  const pose::LinearModel m = pose::train_balanced_ridge(d.f, d.labels, d.all, {0.1}).front();
  if (out != nullptr) *out = m;
  return pose::pose_linear_blob_bytes(spec, m, mirror);
}

TEST(PoseLinear, EngineScoresMatchScalarAndOfflineOnEveryIsaWithoutAllocation) {
  test::RestoreIsa restore;
  for (const PoseFeatureSpec spec :
       {PoseFeatureSpec{PoseFeatureKind::kGmHog, true}, PoseFeatureSpec{PoseFeatureKind::kGreyGmHogLbp, false}}) {
    pose::LinearModel offline;
    const std::vector<std::uint8_t> blob = linear_blob(spec, false, &offline);
    PoseModel model;
    ASSERT_EQ(model.open(blob.data(), blob.size()), Status::kOk) << model.error();
    EXPECT_TRUE(model.linear());
    EXPECT_STREQ(model.solver_name(), "linear");
    std::vector<std::uint8_t> buf(PoseClassifier::arena_bytes(model));
    Arena arena(buf.data(), buf.size());
    PoseClassifier pose;
    ASSERT_EQ(pose.init(model, arena), Status::kOk);

    // Random unit feature vectors and real ones.
    std::mt19937 rng(5);
    std::normal_distribution<float> g(0, 1);
    Eigen::MatrixXf queries(pose.dims(), 6);
    for (Eigen::Index j = 0; j < queries.cols(); ++j) {
      for (Eigen::Index i = 0; i < queries.rows(); ++i) queries(i, j) = std::fabs(g(rng));
      queries.col(j).normalize();
    }
    const Eigen::MatrixXf expected = pose::linear_scores(offline, queries);

    std::vector<Isa> isas = test::available_vector_isas();
    isas.insert(isas.begin(), Isa::Scalar);
    std::vector<std::array<float, kPoseClassCount>> scalar_scores;
    for (Isa isa : isas) {
      ASSERT_TRUE(force_isa(isa));
      for (Eigen::Index j = 0; j < queries.cols(); ++j) {
        PoseResult r;
        {
          test::AllocationScope scope;
          ASSERT_EQ(pose.classify_features(queries.col(j).data(), &r), Status::kOk);
          EXPECT_EQ(scope.allocations(), 0u);
        }
        std::array<float, kPoseClassCount> s;
        for (int k = 0; k < kPoseClassCount; ++k) {
          s[k] = r.scores[k];
          // The linalg kernels' stated tolerance: 1e-5 x sum |w_i y_i| (+ the bias, exact).
          const float bound = 1e-5f * (offline.weights.row(k).cwiseAbs() * queries.col(j).cwiseAbs()).sum() + 1e-6f;
          EXPECT_NEAR(s[k], expected(k, j), 4 * bound + 1e-5f) << isa_name(isa) << " class " << k;
          if (isa != Isa::Scalar) {
            EXPECT_NEAR(s[k], scalar_scores[static_cast<std::size_t>(j)][k], 2 * bound);
          }
        }
        if (isa == Isa::Scalar) scalar_scores.push_back(s);
        Eigen::Index best;
        expected.col(j).maxCoeff(&best);
        EXPECT_EQ(static_cast<int>(r.label), static_cast<int>(best)) << isa_name(isa);
      }
    }
  }
}

TEST(PoseLinear, MirrorAveragedClassifyIsSymmetricAndAllocationFree) {
  test::RestoreIsa restore;
  const PoseFeatureSpec spec{PoseFeatureKind::kGmHog, true};
  const std::vector<std::uint8_t> blob = linear_blob(spec, true);
  PoseModel model;
  ASSERT_EQ(model.open(blob.data(), blob.size()), Status::kOk) << model.error();
  std::vector<std::uint8_t> buf(PoseClassifier::arena_bytes(model));
  Arena arena(buf.data(), buf.size());
  PoseClassifier pose;
  ASSERT_EQ(pose.init(model, arena), Status::kOk);
  std::mt19937 rng(9);
  std::vector<std::uint8_t> px(160 * 120), flipped(px.size());
  for (auto& p : px) p = static_cast<std::uint8_t>(rng() & 255);
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x) flipped[y * 160 + x] = px[y * 160 + 159 - x];
  const ImageView a{px.data(), 160, 120, 160, PixelFormat::kGray8},
      b{flipped.data(), 160, 120, 160, PixelFormat::kGray8};
  std::vector<Isa> isas = test::available_vector_isas();
  isas.insert(isas.begin(), Isa::Scalar);
  for (Isa isa : isas) {
    ASSERT_TRUE(force_isa(isa));
    PoseResult ra, rb;
    {
      test::AllocationScope scope;
      ASSERT_EQ(pose.classify(a, Box{40, 20, 80, 80}, &ra), Status::kOk);
      ASSERT_EQ(pose.classify(b, Box{40, 20, 80, 80}, &rb), Status::kOk);
      EXPECT_EQ(scope.allocations(), 0u);
    }
    for (int k = 0; k < kPoseClassCount; ++k)
      EXPECT_NEAR(ra.scores[k], rb.scores[mirrored_pose_class(k)], 1e-4f) << isa_name(isa);
  }
}

// Rewrites one section's bytes (and reseals the CRC).
std::vector<std::uint8_t> edit_section(const std::vector<std::uint8_t>& blob, std::uint32_t id,
                                       void (*edit)(std::uint8_t* data, std::size_t bytes)) {
  std::vector<std::uint8_t> b = blob;
  blob::BlobHeader h;
  std::memcpy(&h, b.data(), sizeof h);
  const auto* table = reinterpret_cast<const blob::BlobSectionEntry*>(b.data() + blob::kHeaderBytes);
  for (std::uint32_t i = 0; i < h.section_count; ++i)
    if (table[i].id == id) edit(b.data() + table[i].offset, table[i].count * table[i].element_size);
  reseal_blob_crc(&b);
  return b;
}

TEST(PoseLinear, InconsistentLinearBlobsAreRefused) {
  const PoseFeatureSpec spec{PoseFeatureKind::kGmHog, false};
  pose::LinearModel m;
  const std::vector<std::uint8_t> good = linear_blob(spec, false, &m);
  PoseModel model;
  ASSERT_EQ(model.open(good.data(), good.size()), Status::kOk) << model.error();

  struct Case {
    const char* what;
    std::vector<std::uint8_t> blob;
    const char* message;
  };
  auto params = [&](void (*edit)(std::uint8_t*, std::size_t)) { return edit_section(good, kPoseSectionParams, edit); };
  std::vector<Case> cases;
  cases.push_back(
      {"rank", params([](std::uint8_t* d, std::size_t) { reinterpret_cast<PoseModelParams*>(d)->rank = 3; }), "rank"});
  cases.push_back({"atoms",
                   params([](std::uint8_t* d, std::size_t) { reinterpret_cast<PoseModelParams*>(d)->atoms = 8; }),
                   "atoms"});
  cases.push_back({"decision",
                   params([](std::uint8_t* d, std::size_t) { reinterpret_cast<PoseModelParams*>(d)->decision = 2; }),
                   "decision"});
  cases.push_back({"dims",
                   params([](std::uint8_t* d, std::size_t) { reinterpret_cast<PoseModelParams*>(d)->dims = 2048; }),
                   "dims"});
  cases.push_back({"non-finite weight",
                   edit_section(good, kPoseSectionLinearWeights,
                                [](std::uint8_t* d, std::size_t n) { reinterpret_cast<float*>(d)[n / 8] = NAN; }),
                   "non-finite"});
  cases.push_back({"non-finite bias",
                   edit_section(good, kPoseSectionLinearBias,
                                [](std::uint8_t* d, std::size_t) { reinterpret_cast<float*>(d)[7] = INFINITY; }),
                   "bias"});
  {
    // Weights of the wrong size, bias missing, an SRC section beside the linear ones.
    PoseModelParams p;
    std::memcpy(
        &p, good.data() + reinterpret_cast<const blob::BlobSectionEntry*>(good.data() + blob::kHeaderBytes)[0].offset,
        sizeof p);
    const std::vector<float> w(static_cast<std::size_t>(m.weights.size()), 0.1f), bias(8, 0.0f);
    BlobWriter short_w(blob::kKindPoseClassifier);
    short_w.add_struct(kPoseSectionParams, p);
    short_w.add_array(kPoseSectionLinearWeights, std::vector<float>(w.begin(), w.end() - 1));
    short_w.add_array(kPoseSectionLinearBias, bias);
    cases.push_back({"weights size", short_w.finish(), "8*dims"});
    BlobWriter no_bias(blob::kKindPoseClassifier);
    no_bias.add_struct(kPoseSectionParams, p);
    no_bias.add_array(kPoseSectionLinearWeights, w);
    cases.push_back({"bias missing", no_bias.finish(), ""});
    BlobWriter extra(blob::kKindPoseClassifier);
    extra.add_struct(kPoseSectionParams, p);
    extra.add_array(kPoseSectionLinearWeights, w);
    extra.add_array(kPoseSectionLinearBias, bias);
    extra.add_array(kPoseSectionProjection, std::vector<float>{1, 2});
    cases.push_back({"SRC section", extra.finish(), "SRC section"});
  }
  for (const Case& c : cases) {
    EXPECT_EQ(model.open(c.blob.data(), c.blob.size()), Status::kBadModel) << c.what;
    EXPECT_FALSE(model.valid()) << c.what;
    EXPECT_NE(std::string(model.error()).find(c.message), std::string::npos) << c.what << ": " << model.error();
  }
}

}  // namespace
}  // namespace ubd
