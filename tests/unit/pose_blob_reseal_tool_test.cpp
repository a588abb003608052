// Corruption past the CRC: pose blobs with one bit flipped and the CRC recomputed ("re-sealed")
// must each be rejected by PoseModel::open or classify to finite scores and a label among the 8
// classes. Counts how many flips are accepted and how many of those change the result, for the
// README's reliability table. A small trained blob is flipped at every byte, the shipped one at a
// sample of positions. UBD_WRITE_POSE_SEED=<path> also writes the small blob there (the
// pose_blob_fuzzer's seed, tests/fuzz/seeds/pose_small.ubm).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>

#include "engine/blob/blob_format.h"
#include "engine/blob/crc32.h"
#include "engine/pose/pose_classifier.h"
#include "engine/pose/pose_features.h"
#include "models/pose/pose_blob_export.h"
#include "models/pose/src_classifier.h"
#include "platform/arena.h"
#include "tests/support/in_arena.h"
#include "tests/support/test_data.h"

namespace ubd {
namespace {

std::vector<std::uint8_t> small_trained_blob() {
  const PoseFeatureSpec spec{PoseFeatureKind::kHog, false, 0.0f};
  test::InArena<PoseFeatureExtractor> fx;
  EXPECT_EQ(fx.init(spec), Status::kOk);
  constexpr int kAtoms = 24;
  Eigen::MatrixXf f(fx.dims(), kAtoms);
  std::vector<int> labels;
  std::vector<std::size_t> all;
  std::mt19937 rng(7);
  std::vector<std::uint8_t> crop(64 * 64);
  for (int j = 0; j < kAtoms; ++j) {
    for (auto& p : crop) p = static_cast<std::uint8_t>(rng() & 255);
    EXPECT_EQ(fx.compute_from_crop(crop.data(), f.col(j).data()), Status::kOk);
    labels.push_back(j % kPoseClassCount);
    all.push_back(static_cast<std::size_t>(j));
  }
  const pose::Dictionary dict = pose::build_dictionary(f, labels, all);
  const pose::PinvFactors factors = pose::pseudoinverse_factors(dict, 8);
  return pose::pose_blob_bytes(spec, dict, factors, false);
}

struct Frame {
  std::vector<std::uint8_t> px;
  ImageView view;
};

Frame test_frame() {
  Frame f;
  f.px.resize(160 * 160 * 3);
  std::mt19937 rng(3);
  for (std::size_t i = 0; i < f.px.size(); ++i) f.px[i] = static_cast<std::uint8_t>((rng() & 63) + (i / 480) % 128);
  f.view = ImageView{f.px.data(), 160, 160, 160 * 3, PixelFormat::kRgb8};
  return f;
}

// Opens and classifies; false when rejected. Aborts the test on a non-finite or out-of-range result.
bool classify(const std::vector<std::uint64_t>& storage, std::size_t size, const Frame& frame, PoseResult* out) {
  PoseModel model;
  if (model.open(storage.data(), size) != Status::kOk) return false;
  std::vector<std::uint8_t> buf(PoseClassifier::arena_bytes(model));
  Arena arena(buf.data(), buf.size());
  PoseClassifier c;
  if (c.init(model, arena) != Status::kOk) return false;
  if (c.classify(frame.view, Box{20, 20, 96, 96}, out) != Status::kOk) return false;
  EXPECT_GE(static_cast<int>(out->label), 0);
  EXPECT_LT(static_cast<int>(out->label), kPoseClassCount);
  for (int k = 0; k < kPoseClassCount; ++k) EXPECT_TRUE(std::isfinite(out->scores[k]));
  return true;
}

struct Tally {
  int flips = 0, accepted = 0, changed = 0;
};

Tally flip_and_reseal(const std::vector<std::uint8_t>& blob, std::size_t stride) {
  const Frame frame = test_frame();
  std::vector<std::uint64_t> storage(blob.size() / 8 + 1);
  std::memcpy(storage.data(), blob.data(), blob.size());
  PoseResult base;
  EXPECT_TRUE(classify(storage, blob.size(), frame, &base)) << "the unflipped blob must classify";
  Tally t;
  auto* bytes = reinterpret_cast<std::uint8_t*>(storage.data());
  for (std::size_t pos = blob::kCrcStart; pos < blob.size(); pos += stride) {
    std::memcpy(storage.data(), blob.data(), blob.size());
    bytes[pos] ^= static_cast<std::uint8_t>(1u << (pos % 8));
    const std::uint32_t crc = crc32(bytes + blob::kCrcStart, blob.size() - blob::kCrcStart);
    std::memcpy(bytes + 24, &crc, 4);
    ++t.flips;
    PoseResult r;
    if (!classify(storage, blob.size(), frame, &r)) continue;
    ++t.accepted;
    bool same = r.label == base.label;
    for (int k = 0; k < kPoseClassCount && same; ++k) same = std::fabs(r.scores[k] - base.scores[k]) < 1e-4f;
    if (!same) ++t.changed;
  }
  return t;
}

TEST(PoseBlobReseal, EveryFlippedSmallBlobIsRejectedOrGivesFiniteResults) {
  const std::vector<std::uint8_t> blob = small_trained_blob();
  ASSERT_FALSE(blob.empty());
  if (const char* seed = std::getenv("UBD_WRITE_POSE_SEED"))
    std::ofstream(seed, std::ios::binary)
        .write(reinterpret_cast<const char*>(blob.data()), static_cast<std::streamsize>(blob.size()));
  const Tally t = flip_and_reseal(blob, 1);
  std::printf("small blob (%zu bytes): %d flips re-sealed, %d accepted, %d of them change the result\n", blob.size(),
              t.flips, t.accepted, t.changed);
  EXPECT_GT(t.flips, 0);
  // The flips still accepted sit in low mantissa bits; a small share at most changes anything.
  EXPECT_LE(t.changed, t.flips / 20);
}

TEST(PoseBlobReseal, FlippedShippedBlobIsRejectedOrGivesFiniteResults) {
  std::ifstream in(test::data_path("../models/shipped/pose.ubm"), std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  ASSERT_FALSE(s.empty());
  const std::vector<std::uint8_t> blob(s.begin(), s.end());
  const Tally t = flip_and_reseal(blob, 4001);  // ~400 positions across every section
  std::printf("shipped pose.ubm: %d flips re-sealed, %d accepted, %d of them change the result\n", t.flips, t.accepted,
              t.changed);
  EXPECT_GT(t.flips, 20);
  // The shipped blob is a linear model: its weights carry no redundancy that a check could test
  // (unlike SRC's orthonormal factors), so a re-sealed flip in a weight's sign or top bits may
  // change scores; what holds is finite scores and no crash (classify() checks), and the CRC
  // catches accidental corruption. About a quarter of a float's bits are such bits.
  EXPECT_LE(t.changed, t.flips / 4);
}

}  // namespace
}  // namespace ubd
