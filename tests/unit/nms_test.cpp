// NMS as DESIGN.md section 4 states it (the toolbox's bbNms 'maxg' with ovrDnm 'min').
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "engine/detect/nms.h"

namespace ubd {
namespace {

Candidate cand(float x, float y, float w, float h, float score, std::uint64_t order = 0) {
  return Candidate{Detection{Box{x, y, w, h}, score}, order};
}

std::vector<Candidate> run(std::vector<Candidate> c, const NmsParams& p = NmsParams()) {
  std::vector<std::uint8_t> scratch(c.size() + 1);
  c.resize(static_cast<std::size_t>(non_max_suppression(c.data(), static_cast<int>(c.size()), p, scratch.data())));
  return c;
}

TEST(BoxOverlap, MinAreaAndUnionDenominators) {
  const Box a{0, 0, 10, 10}, b{5, 0, 10, 10}, inner{2, 2, 4, 4}, apart{10, 0, 5, 5};
  EXPECT_DOUBLE_EQ(box_overlap(a, b, detector_blob::NmsOverlap::kMin), 0.5);
  EXPECT_DOUBLE_EQ(box_overlap(a, b, detector_blob::NmsOverlap::kUnion), 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(box_overlap(a, inner, detector_blob::NmsOverlap::kMin), 1.0);  // contained: full overlap
  EXPECT_DOUBLE_EQ(box_overlap(a, apart, detector_blob::NmsOverlap::kMin), 0.0);  // touching edges
}

TEST(Nms, HigherScoreSuppressesOverlapAboveThreshold) {
  // b overlaps a by 0.7 of the smaller box (> .65): a is suppressed; d and c overlap b little.
  const auto kept = run(
      {cand(0, 0, 10, 10, 1.f), cand(3, 0, 10, 10, 2.f), cand(-4, 20, 10, 10, 0.5f), cand(-4, 0, 10, 10, 0.9f)});
  // Sorted: b(2.0) a(1.0) d(0.9) c(0.5). a vs b: iw 7 -> 0.7 -> a suppressed.
  // d vs b: iw = 6-3 = 3 -> 0.3 kept. c is far away: kept.
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept[0].detection.score, 2.f);
  EXPECT_EQ(kept[1].detection.score, 0.9f);
  EXPECT_EQ(kept[2].detection.score, 0.5f);
}

TEST(Nms, ExactlyAtThresholdIsNotSuppressed) {
  NmsParams p;
  p.overlap = 0.5f;
  const auto kept = run({cand(0, 0, 10, 10, 2.f), cand(5, 0, 10, 10, 1.f)}, p);  // overlap exactly 0.5
  EXPECT_EQ(kept.size(), 2u);
}

TEST(Nms, SuppressedBoxesSuppressNothing) {
  // a > b > c; a suppresses b, b would suppress c, but a does not overlap c enough: c survives.
  const auto kept = run({cand(0, 0, 10, 10, 3.f), cand(3, 0, 10, 10, 2.f), cand(6, 0, 10, 10, 1.f)});
  // a-b: 0.7 (suppress). a-c: 0.4 (keep). b-c: 0.7 but b is suppressed.
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].detection.score, 3.f);
  EXPECT_EQ(kept[1].detection.score, 1.f);
}

TEST(Nms, SmallBoxInsideLargeIsSuppressedWithMinDenominatorOnly) {
  const std::vector<Candidate> boxes = {cand(0, 0, 100, 100, 2.f), cand(10, 10, 20, 20, 1.f)};
  EXPECT_EQ(run(boxes).size(), 1u);  // intersection / smaller area = 1
  NmsParams u;
  u.overlap_kind = detector_blob::NmsOverlap::kUnion;
  EXPECT_EQ(run(boxes, u).size(), 2u);  // intersection / union = 0.04
}

TEST(Nms, TiesAreBrokenByOrderAndScoreThresholdDrops) {
  const auto kept = run({cand(0, 0, 10, 10, 1.f, 7), cand(1, 0, 10, 10, 1.f, 3), cand(50, 0, 10, 10, -2.f, 1)});
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].order, 3u);  // equal scores: the earlier one (toolbox order) wins
  NmsParams p;
  p.score_threshold = 0.f;
  EXPECT_EQ(run({cand(0, 0, 1, 1, 0.f), cand(5, 5, 1, 1, 0.5f)}, p).size(), 1u);  // kept iff score > thr
}

TEST(Nms, AcrossMembersOnlyLeavesAMembersOwnBoxesAlone) {
  // Three heavily overlapping boxes: two of member 0, one of member 1 (between them in score).
  std::vector<Candidate> c = {cand(0, 0, 10, 10, 3.f, 0), cand(1, 0, 10, 10, 1.f, 1), cand(2, 0, 10, 10, 2.f, 2)};
  c[2].detection.member = 1;
  NmsParams p;
  ASSERT_EQ(run(c, p).size(), 1u);  // plain NMS: the best box suppresses both others
  p.across_members_only = true;
  const auto kept = run(c, p);
  // 3.0 (member 0) suppresses 2.0 (member 1) but not 1.0 (member 0 again).
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].detection.score, 3.f);
  EXPECT_EQ(kept[1].detection.score, 1.f);
}

TEST(Nms, NoneTypeOnlySorts) {
  NmsParams p;
  p.type = detector_blob::NmsType::kNone;
  const auto kept = run({cand(0, 0, 10, 10, 1.f), cand(0, 0, 10, 10, 3.f), cand(0, 0, 10, 10, 2.f)}, p);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept[0].detection.score, 3.f);
  EXPECT_EQ(kept[2].detection.score, 1.f);
  EXPECT_EQ(run({}, NmsParams()).size(), 0u);
}

// Box voting (NmsParams::vote_iou), worked out by hand. Every box's source is its box doubled,
// so that both are seen to move by the same weights.
Candidate voter(float x, float y, float w, float h, float score) {
  Candidate c = cand(x, y, w, h, score);
  c.detection.source = Box{2 * x, 2 * y, 2 * w, 2 * h};
  return c;
}

TEST(NmsVoting, TheKeptBoxTakesTheScoreWeightedPlaceOfTheBoxesItSuppressed) {
  NmsParams p;
  p.vote_iou = 0.5f;
  const auto kept = run({voter(0, 0, 10, 10, 3.f), voter(1, 0, 10, 10, 1.f),  // IoU 90/110: votes with weight 1
                         voter(3, 0, 10, 10, 2.f),    // min overlap 0.7 (suppressed), IoU 70/130: votes
                         voter(2, 2, 6, 6, 0.5f),     // inside (suppressed), IoU 0.36: does not vote
                         voter(0.5f, 0, 10, 10, -1),  // suppressed, votes with weight 0
                         voter(50, 0, 10, 10, 1.f)},  // alone: kept where it is
                        p);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].detection.score, 3.f);  // scores do not change
  EXPECT_NEAR(kept[0].detection.box.x, (3 * 0 + 1 * 1 + 2 * 3) / 6.0, 1e-6);
  EXPECT_EQ(kept[0].detection.box.y, 0.f);
  EXPECT_EQ(kept[0].detection.box.w, 10.f);
  EXPECT_NEAR(kept[0].detection.source.x, 2 * 7 / 6.0, 1e-6);
  EXPECT_EQ(kept[0].detection.source.w, 20.f);
  EXPECT_EQ(kept[1].detection.box.x, 50.f);
  EXPECT_EQ(kept[1].detection.source.x, 100.f);
  // A kept box scoring <= 0 keeps a small weight: a positive neighbour moves it almost all the way.
  p.overlap_kind = detector_blob::NmsOverlap::kUnion;
  p.overlap = 0.3f;
  const auto low = run({voter(0, 0, 10, 10, -1.f), voter(1, 0, 10, 10, -2.f)}, p);
  ASSERT_EQ(low.size(), 1u);
  EXPECT_EQ(low[0].detection.box.x, 0.f);  // weights 1e-3 and 0
}

TEST(NmsVoting, WhichBoxesAreKeptDoesNotChange) {
  std::mt19937 random(11);
  std::uniform_real_distribution<float> place(0, 200), side(10, 60), score(-2, 10);
  std::vector<Candidate> boxes;
  for (int i = 0; i < 300; ++i) {
    const float s = side(random);
    boxes.push_back(cand(place(random), place(random), s, s, score(random), static_cast<std::uint64_t>(i)));
  }
  for (detector_blob::NmsOverlap kind : {detector_blob::NmsOverlap::kMin, detector_blob::NmsOverlap::kUnion}) {
    NmsParams plain;
    plain.overlap_kind = kind;
    NmsParams voting = plain;
    voting.vote_iou = 0.5f;
    const auto a = run(boxes, plain), b = run(boxes, voting);
    ASSERT_EQ(a.size(), b.size());
    int moved = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].order, b[i].order) << i;
      EXPECT_EQ(a[i].detection.score, b[i].detection.score) << i;
      moved += a[i].detection.box.x != b[i].detection.box.x;
    }
    EXPECT_GT(moved, 0);  // the test's boxes do cluster
  }
}

}  // namespace
}  // namespace ubd
