// Pose blob + engine classifier: a blob exported offline is accepted, classifies exactly as
// the offline pseudoinverse SRC does on the same features (every decision rule, ridge
// factors, the colour option), without heap allocation; wrong kinds, inconsistent sections
// and bad boxes are refused with clear errors.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "engine/blob/blob_format.h"
#include "engine/pose/pose_classifier.h"
#include "models/format/blob_writer.h"
#include "models/pose/pose_blob_export.h"
#include "models/pose/src_classifier.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/in_arena.h"
#include "tests/support/pose_images.h"

namespace ubd {
namespace {

using Grey = test::PixelImage;

Grey random_grey(int w, int h, unsigned seed) { return test::mt_noise_image(w, h, PixelFormat::kGray8, seed); }

// A small dictionary of real features: random crops, labels round-robin.
struct Trained {
  PoseFeatureSpec spec;
  pose::Dictionary dict;
  pose::PinvFactors factors;
  std::vector<std::uint8_t> blob;
};

Trained train_random(const PoseFeatureSpec& spec, int atoms, int rank, bool mirror_average = false) {
  test::InArena<PoseFeatureExtractor> fx;
  EXPECT_EQ(fx.init(spec), Status::kOk);
  Eigen::MatrixXf f(fx.dims(), atoms);
  std::vector<int> labels;
  std::vector<std::size_t> all;
  for (int j = 0; j < atoms; ++j) {
    const Grey g = random_grey(64, 64, 100 + j);
    EXPECT_EQ(fx.compute_from_crop(g.px.data(), f.col(j).data()), Status::kOk);
    labels.push_back(j % kPoseClassCount);
    all.push_back(j);
  }
  Trained t;
  t.spec = spec;
  t.dict = pose::build_dictionary(f, labels, all);
  t.factors = pose::pseudoinverse_factors(t.dict, rank);
  t.blob = pose::pose_blob_bytes(spec, t.dict, t.factors, mirror_average);
  return t;
}

TEST(PoseClassifier, EngineMatchesOfflineSrcWithoutAllocation) {
  for (const PoseFeatureSpec spec :
       {PoseFeatureSpec{PoseFeatureKind::kHog, false}, PoseFeatureSpec{PoseFeatureKind::kGmHogLbp, true}}) {
    const Trained t = train_random(spec, 40, 0);
    PoseModel model;
    ASSERT_EQ(model.open(t.blob.data(), t.blob.size()), Status::kOk) << model.error();
    EXPECT_EQ(model.params().atoms, 40u);
    test::InArena<PoseClassifier> pose;
    ASSERT_EQ(pose.init(model), Status::kOk);
    EXPECT_EQ(pose.arena_used() + Arena::kAlign, pose.arena_memory_bytes())
        << "arena_bytes is exact (plus the alignment slack)";

    const Grey frame = random_grey(200, 150, 7);
    const Box box{40.5f, 30.0f, 70.0f, 70.0f};
    PoseResult r;
    {
      test::AllocationScope scope;
      ASSERT_EQ(pose.classify(frame.view(), box, &r), Status::kOk);
      EXPECT_EQ(scope.allocations(), 0u);
    }
    // Offline on the same features.
    test::InArena<PoseFeatureExtractor> fx;
    ASSERT_EQ(fx.init(spec), Status::kOk);
    Eigen::MatrixXf y(fx.dims(), 1);
    ASSERT_EQ(fx.compute(frame.view(), box, y.data()), Status::kOk);
    const Eigen::MatrixXf a = pose::solve_pinv(t.factors, y);
    const pose::SrcDecision d = pose::src_decide(t.dict, a.data());
    EXPECT_EQ(static_cast<int>(r.label), d.label) << pose_feature_name(spec);
    double l1 = 0;
    for (int k = 0; k < kPoseClassCount; ++k) {
      EXPECT_NEAR(r.scores[k], d.scores[k], 1e-3) << k;
      l1 += r.scores[k];
    }
    EXPECT_LE(l1, 1.0 + 1e-4);
    // A training atom itself is recovered exactly by the full-rank pinv when atoms < dims.
    PoseResult self;
    ASSERT_EQ(pose.classify_features(t.dict.atoms.col(t.dict.ranges[3]).data(), &self), Status::kOk);
    EXPECT_EQ(static_cast<int>(self.label), 3);
    EXPECT_NEAR(self.scores[3], 1.0f, 1e-2f);
  }
}

using Bgr = test::PixelImage;

Bgr random_bgr(int w, int h, unsigned seed) { return test::mt_noise_image(w, h, PixelFormat::kBgr8, seed); }

TEST(PoseClassifier, EngineMatchesOfflineForEveryRuleRidgeAndColour) {
  const PoseFeatureSpec spec{PoseFeatureKind::kGmHog, true, 2.0f};
  test::InArena<PoseFeatureExtractor> fx;
  ASSERT_EQ(fx.init(spec), Status::kOk);
  const int atoms = 48;
  Eigen::MatrixXf f(fx.dims(), atoms);
  std::vector<int> labels;
  std::vector<std::size_t> all;
  for (int j = 0; j < atoms; ++j) {
    const Bgr b = random_bgr(64, 64, 300 + j);
    ASSERT_EQ(fx.compute(b.view(), Box{0, 0, 64, 64}, f.col(j).data()), Status::kOk);
    labels.push_back(j % kPoseClassCount);
    all.push_back(j);
  }
  const pose::Dictionary dict = pose::build_dictionary(f, labels, all);
  const pose::PinvFactors factors = pose::src_factors(pose::dictionary_svd(dict), 30, 0.2);
  const Bgr frame = random_bgr(200, 150, 9);
  const Box box{40.5f, 30.0f, 70.0f, 70.0f};
  // The offline query and its mirror, as the engine builds them.
  Eigen::MatrixXf y(fx.dims(), 1), ym(fx.dims(), 1);
  ASSERT_EQ(fx.compute(frame.view(), box, y.data()), Status::kOk);
  {
    std::vector<std::uint8_t> g(fx.last_crop(), fx.last_crop() + 64 * 64), c(64 * 64 * 3);
    std::vector<std::uint8_t> gm(64 * 64);
    for (int r = 0; r < 64; ++r)
      for (int x = 0; x < 64; ++x) {
        gm[r * 64 + x] = g[r * 64 + 63 - x];
        for (int k = 0; k < 3; ++k) c[(r * 64 + x) * 3 + k] = fx.last_colour_crop()[(r * 64 + 63 - x) * 3 + k];
      }
    ASSERT_EQ(fx.compute_from_crops(gm.data(), c.data(), ym.data()), Status::kOk);
  }
  for (std::uint32_t rule = 0; rule < kPoseDecisionCount; ++rule) {
    const PoseDecision d = static_cast<PoseDecision>(rule);
    const std::vector<std::uint8_t> blob = pose::pose_blob_bytes(spec, dict, factors, true, d);
    PoseModel model;
    ASSERT_EQ(model.open(blob.data(), blob.size()), Status::kOk) << model.error();
    EXPECT_EQ(model.decision(), d);
    EXPECT_EQ(model.subspace_atoms() != nullptr, pose_decision_needs_atoms(d));
    EXPECT_FLOAT_EQ(model.params().ridge, 0.2f);
    EXPECT_FLOAT_EQ(model.feature_spec().luv_weight, 2.0f);
    test::InArena<PoseClassifier> pose;
    ASSERT_EQ(pose.init(model), Status::kOk);
    EXPECT_EQ(pose.arena_used() + Arena::kAlign, pose.arena_memory_bytes())
        << "arena_bytes is exact (plus the alignment slack)";
    PoseResult r;
    {
      test::AllocationScope scope;
      ASSERT_EQ(pose.classify(frame.view(), box, &r), Status::kOk);
      EXPECT_EQ(scope.allocations(), 0u);
    }
    const std::vector<int> offline = pose::src_rule_labels(dict, factors, d, y, &ym);
    EXPECT_EQ(static_cast<int>(r.label), offline[0]) << pose_decision_name(d);
  }
}

TEST(PoseClassifier, MirrorAveragedModelIsLeftRightSymmetric) {
  // With mirror averaging, the mirrored scene must get exactly the mirrored scores.
  const Trained t = train_random({PoseFeatureKind::kGreyGmHogLbp, false}, 32, 20, true);
  PoseModel model;
  ASSERT_EQ(model.open(t.blob.data(), t.blob.size()), Status::kOk) << model.error();
  EXPECT_EQ(model.params().mirror_average, 1u);
  test::InArena<PoseClassifier> pose;
  ASSERT_EQ(pose.init(model), Status::kOk);
  const Grey g = random_grey(160, 120, 21);
  const Grey m = test::mirrored(g);
  const Box box{30.0f, 20.0f, 64.0f, 64.0f}, mbox{160.0f - 30.0f - 64.0f, 20.0f, 64.0f, 64.0f};
  PoseResult a, b;
  {
    test::AllocationScope scope;
    ASSERT_EQ(pose.classify(g.view(), box, &a), Status::kOk);
    EXPECT_EQ(scope.allocations(), 0u);
  }
  ASSERT_EQ(pose.classify(m.view(), mbox, &b), Status::kOk);
  for (int k = 0; k < kPoseClassCount; ++k) EXPECT_NEAR(a.scores[k], b.scores[mirrored_pose_class(k)], 1e-5f) << k;
  EXPECT_EQ(mirrored_pose_class(static_cast<int>(a.label)), static_cast<int>(b.label));
}

TEST(PoseClassifier, BadBoxesAndMisuseAreErrors) {
  const Trained t = train_random({PoseFeatureKind::kGreyGmHog, false}, 16, 8);
  PoseModel model;
  ASSERT_EQ(model.open(t.blob.data(), t.blob.size()), Status::kOk) << model.error();
  std::vector<std::uint8_t> buf(PoseClassifier::arena_bytes(model));
  Arena arena(buf.data(), buf.size());
  PoseClassifier pose;
  const Grey frame = random_grey(120, 90, 3);
  PoseResult r;
  EXPECT_EQ(pose.classify(frame.view(), Box{10, 10, 40, 40}, &r), Status::kNotInitialised);
  ASSERT_EQ(pose.init(model, arena), Status::kOk);
  EXPECT_EQ(pose.classify(frame.view(), Box{500, 10, 40, 40}, &r), Status::kBadBox);
  EXPECT_EQ(pose.classify(frame.view(), Box{10, 10, 3, 3}, &r), Status::kBadBox);
  EXPECT_EQ(pose.classify(frame.view(), Box{10, 10, INFINITY, 40}, &r), Status::kBadBox);
  EXPECT_EQ(pose.classify(frame.view(), Box{10, 10, 40, 40}, nullptr), Status::kNullPointer);
  ImageView null_frame = frame.view();
  null_frame.data = nullptr;
  EXPECT_EQ(pose.classify(null_frame, Box{10, 10, 40, 40}, &r), Status::kNullPointer);
  // Too small an arena is refused.
  std::vector<std::uint8_t> small(PoseClassifier::arena_bytes(model) / 4);
  Arena tight(small.data(), small.size());
  PoseClassifier p2;
  EXPECT_NE(p2.init(model, tight), Status::kOk);
}

// Edits the params section of a blob in place (and reseals the CRC).
std::vector<std::uint8_t> with_params(const std::vector<std::uint8_t>& blob, void (*edit)(PoseModelParams*)) {
  std::vector<std::uint8_t> b = blob;
  const auto* table = reinterpret_cast<const blob::BlobSectionEntry*>(b.data() + blob::kHeaderBytes);
  for (int i = 0; i < 4; ++i)
    if (table[i].id == kPoseSectionParams) {
      PoseModelParams p;
      std::memcpy(&p, b.data() + table[i].offset, sizeof p);
      edit(&p);
      std::memcpy(b.data() + table[i].offset, &p, sizeof p);
    }
  reseal_blob_crc(&b);
  return b;
}

TEST(PoseModel, RejectsWrongKindAndInconsistentSections) {
  const Trained t = train_random({PoseFeatureKind::kGmHog, false}, 16, 0);
  PoseModel m;
  ASSERT_EQ(m.open(t.blob.data(), t.blob.size()), Status::kOk) << m.error();

  BlobWriter detector(blob::kKindDetector);
  detector.add_array(1, std::vector<float>{1, 2, 3});
  const std::vector<std::uint8_t> det = detector.finish();
  EXPECT_EQ(m.open(det.data(), det.size()), Status::kBadModel);
  EXPECT_FALSE(m.valid());
  EXPECT_NE(std::string(m.error()), "");

  struct Case {
    const char* what;
    void (*edit)(PoseModelParams*);
    const char* message;
  };
  const Case cases[] = {
      {"dims", [](PoseModelParams* p) { p->dims = 1000; }, "dims"},
      {"kind", [](PoseModelParams* p) { p->feature_kind = 9; }, "feature kind"},
      {"hog multiscale", [](PoseModelParams* p) { p->feature_kind = 0, p->multiscale = 1, p->dims = 756; }, "HOG"},
      {"classes", [](PoseModelParams* p) { p->class_count = 4; }, "classes"},
      {"solver", [](PoseModelParams* p) { p->solver = 7; }, "solver"},
      {"rank", [](PoseModelParams* p) { p->rank = p->atoms + 1; }, "rank"},
      {"atoms", [](PoseModelParams* p) { p->atoms = 17; }, "expansion"},
      {"shrink", [](PoseModelParams* p) { p->shrink = 8; }, "shrink"},
      {"norm", [](PoseModelParams* p) { p->norm_const = 0.01f; }, "normalisation"},
      {"mirror flag", [](PoseModelParams* p) { p->mirror_average = 2; }, "mirror"},
      {"decision", [](PoseModelParams* p) { p->decision = 9; }, "decision"},
      {"residual rule without W", [](PoseModelParams* p) { p->decision = 2; }, "section"},
      {"ridge", [](PoseModelParams* p) { p->ridge = -1.0f; }, "ridge"},
      {"luv weight", [](PoseModelParams* p) { p->luv_weight = NAN; }, "LUV"},
      {"luv dims", [](PoseModelParams* p) { p->luv_weight = 1.0f; }, "dims"},
  };
  for (const Case& c : cases) {
    const std::vector<std::uint8_t> b = with_params(t.blob, c.edit);
    EXPECT_EQ(m.open(b.data(), b.size()), Status::kBadModel) << c.what;
    EXPECT_NE(std::string(m.error()).find(c.message), std::string::npos) << c.what << ": " << m.error();
  }
  // Truncated and corrupted blobs: the container catches them.
  EXPECT_EQ(m.open(t.blob.data(), t.blob.size() - 64), Status::kBadModel);
  std::vector<std::uint8_t> flipped = t.blob;
  flipped[flipped.size() / 2] ^= 0x40;
  EXPECT_EQ(m.open(flipped.data(), flipped.size()), Status::kBadModel);
  EXPECT_EQ(m.open(nullptr, 100), Status::kBadModel);
}

}  // namespace
}  // namespace ubd
