// Agreement fusion (engine/detect/bundle_fusion.h) on hand-made boxes whose outcome is worked
// out by hand: each member's own NMS first, then a later member's box adds weight x its score
// to the earlier member's box it overlaps most (IoU >= the threshold) and is dropped, at most
// one such opinion per member for each box.
#include <gtest/gtest.h>

#include <vector>

#include "engine/detect/bundle_fusion.h"

namespace ubd {
namespace {

Candidate make(int member, Box square, float score, std::uint64_t order, Box own = Box{}) {
  Candidate c{};
  c.detection.box = square;
  c.detection.source = own.w > 0 ? own : square;
  c.detection.score = score;
  c.detection.member = member;
  c.order = order;
  return c;
}

NmsParams greedy_min() {
  NmsParams p;  // the toolbox's: greedy, intersection over the smaller box > 0.65
  return p;
}

float score_of(const std::vector<Candidate>& c, int n, float x, int member) {
  for (int i = 0; i < n; ++i)
    if (c[i].detection.box.x == x && c[i].detection.member == member) return c[i].detection.score;
  return -1000.f;
}

TEST(AgreementFusion, MemberNmsThenSecondOpinionsOnTheSamePerson) {
  std::vector<Candidate> c = {
      // member 1 (upper body) first in the array: fusion groups by member itself
      make(1, Box{105, 100, 50, 50}, 4.0f, 10),  // B: IoU 0.82 with A -> absorbed, A += 0.5 * 4
      make(1, Box{110, 110, 30, 30}, 1.5f, 11),  // inside B: removed by member 1's own NMS
      make(1, Box{250, 100, 50, 50}, 2.5f, 12),  // C: nobody else saw it -> stays as it is
      make(1, Box{130, 100, 50, 50}, 1.0f, 13),  // D: IoU 0.25 with A, overlap 0.5 with B -> stays
      make(1, Box{395, 100, 50, 50}, 0.5f, 14),  // E: IoU 0.82 with F -> absorbed, F += 0.25
      // member 0 (full body): squares in .box, its own tall boxes in .source
      make(0, Box{100, 100, 50, 50}, 3.0f, 0, Box{100, 100, 50, 120}),  // A
      make(0, Box{102, 102, 50, 50}, 2.0f, 1, Box{102, 102, 50, 120}),  // inside A's own box: member NMS
      make(0, Box{400, 100, 50, 50}, 1.0f, 2, Box{400, 100, 50, 120}),  // F
  };
  const NmsParams own[2] = {greedy_min(), greedy_min()};
  std::vector<std::uint8_t> scratch(c.size());
  const int n = fuse_by_agreement(c.data(), static_cast<int>(c.size()), own, 2, AgreementParams{0.3f, 0.5f},
                                  scratch.data());
  ASSERT_EQ(n, 4);
  // Member 0's boxes first (by score), then member 1's survivors (by score).
  EXPECT_EQ(c[0].detection.member, 0);
  EXPECT_EQ(c[1].detection.member, 0);
  EXPECT_EQ(c[2].detection.member, 1);
  EXPECT_EQ(c[3].detection.member, 1);
  EXPECT_FLOAT_EQ(score_of(c, n, 100, 0), 5.0f);
  EXPECT_FLOAT_EQ(score_of(c, n, 400, 0), 1.25f);
  EXPECT_FLOAT_EQ(score_of(c, n, 250, 1), 2.5f);
  EXPECT_FLOAT_EQ(score_of(c, n, 130, 1), 1.0f);
  // The full-body box keeps its own square and its own box.
  EXPECT_FLOAT_EQ(c[0].detection.box.y, 100.f);
  EXPECT_FLOAT_EQ(c[0].detection.source.h, 120.f);
}

TEST(AgreementFusion, OneOpinionPerMemberAndPerson) {
  // Two upper-body boxes both overlap the full-body square by IoU 0.36 but hardly each other
  // (member NMS keeps both): the stronger one is absorbed, the weaker one stays.
  std::vector<Candidate> c = {
      make(0, Box{100, 100, 100, 100}, 1.0f, 0),
      make(1, Box{100, 100, 60, 60}, 3.0f, 1),
      make(1, Box{140, 140, 60, 60}, 2.0f, 2),
  };
  const NmsParams own[2] = {greedy_min(), greedy_min()};
  std::vector<std::uint8_t> scratch(c.size());
  const int n = fuse_by_agreement(c.data(), 3, own, 2, AgreementParams{0.3f, 1.0f}, scratch.data());
  ASSERT_EQ(n, 2);
  EXPECT_FLOAT_EQ(score_of(c, n, 100, 0), 4.0f);
  EXPECT_FLOAT_EQ(score_of(c, n, 140, 1), 2.0f);
  EXPECT_FLOAT_EQ(score_of(c, n, 100, 1), -1000.f);
}

TEST(AgreementFusion, BelowTheIouThresholdNothingIsAbsorbedAndWeightZeroOnlyDrops) {
  std::vector<Candidate> c = {make(0, Box{0, 0, 50, 50}, 1.0f, 0), make(1, Box{30, 0, 50, 50}, 2.0f, 1)};
  const NmsParams own[2] = {greedy_min(), greedy_min()};
  std::vector<std::uint8_t> scratch(2);
  // IoU = 1000 / 4000 = 0.25.
  std::vector<Candidate> a = c;
  EXPECT_EQ(fuse_by_agreement(a.data(), 2, own, 2, AgreementParams{0.3f, 0.5f}, scratch.data()), 2);
  std::vector<Candidate> b = c;
  ASSERT_EQ(fuse_by_agreement(b.data(), 2, own, 2, AgreementParams{0.25f, 0.0f}, scratch.data()), 1);
  EXPECT_FLOAT_EQ(b[0].detection.score, 1.0f);
  EXPECT_EQ(b[0].detection.member, 0);
}

TEST(AgreementFusion, MemberNmsUsesTheMembersOwnBoxes) {
  // Two full-body boxes side by side whose squares are nested (a square maps the top of a tall
  // box): on the squares one would suppress the other, on the own boxes neither does.
  std::vector<Candidate> c = {
      make(0, Box{100, 100, 40, 40}, 2.0f, 0, Box{90, 100, 60, 150}),
      make(0, Box{110, 110, 20, 20}, 1.0f, 1, Box{105, 110, 30, 200}),
  };
  NmsParams own[1] = {greedy_min()};
  std::vector<std::uint8_t> scratch(2);
  // Own boxes: intersection 30 x 140 = 4200 over the smaller 6000 = 0.7 > 0.65: suppressed.
  std::vector<Candidate> a = c;
  EXPECT_EQ(fuse_by_agreement(a.data(), 2, own, 1, AgreementParams{}, scratch.data()), 1);
  // Make the own boxes overlap less (0.5): both stay although the squares nest.
  c[1].detection.source = Box{130, 110, 30, 200};
  std::vector<Candidate> b = c;
  EXPECT_EQ(fuse_by_agreement(b.data(), 2, own, 1, AgreementParams{}, scratch.data()), 2);
}

TEST(AgreementFusion, BoxVotingMovesTheKeptBoxByTheScoreShares) {
  std::vector<Candidate> c = {
      make(0, Box{100, 100, 50, 50}, 3.0f, 0),
      // IoU 2000 / 4100 = 0.49 with A: share 0.5 x 4 = 2, A moves 2 / (3 + 2) = 0.4 of the way
      make(1, Box{110, 100, 60, 60}, 4.0f, 1),
      // IoU 1520 / 2996 = 0.51 with the moved A (104, 100, 54, 54): share 1, moves 1 / (5 + 1)
      make(2, Box{120, 100, 40, 40}, 2.0f, 2),
  };
  const NmsParams own[3] = {greedy_min(), greedy_min(), greedy_min()};
  std::vector<std::uint8_t> scratch(c.size());
  AgreementParams vote{0.3f, 0.5f, true};
  ASSERT_EQ(fuse_by_agreement(c.data(), 3, own, 3, vote, scratch.data()), 1);
  EXPECT_FLOAT_EQ(c[0].detection.score, 6.0f);
  EXPECT_NEAR(c[0].detection.box.x, 104.0 + 16.0 / 6, 1e-4);
  EXPECT_NEAR(c[0].detection.box.y, 100.0, 1e-4);
  EXPECT_NEAR(c[0].detection.box.w, 54.0 - 14.0 / 6, 1e-4);
  EXPECT_NEAR(c[0].detection.box.h, 54.0 - 14.0 / 6, 1e-4);
  EXPECT_EQ(c[0].detection.member, 0);
}

TEST(AgreementFusion, MemberVotingMovesAMembersKeptBoxBeforeTheOpinions) {
  // Member 0: A and its weaker neighbour B (IoU 2250 / 2750 on the own boxes, which are the
  // squares here); member 1: C, a second opinion on the same person.
  const std::vector<Candidate> start = {make(0, Box{100, 100, 50, 50}, 3.0f, 0),
                                        make(0, Box{105, 100, 50, 50}, 1.0f, 1),
                                        make(1, Box{100, 100, 50, 50}, 2.0f, 2)};
  const NmsParams own[2] = {greedy_min(), greedy_min()};
  std::vector<std::uint8_t> scratch(start.size());
  AgreementParams params{0.3f, 0.5f, false};
  params.member_vote_iou = 0.5f;
  std::vector<Candidate> c = start;
  ASSERT_EQ(fuse_by_agreement(c.data(), 3, own, 2, params, scratch.data()), 1);
  EXPECT_NEAR(c[0].detection.box.x, (3 * 100.0 + 1 * 105.0) / 4, 1e-4);  // B's vote; C only adds score
  EXPECT_NEAR(c[0].detection.source.x, (3 * 100.0 + 1 * 105.0) / 4, 1e-4);
  EXPECT_FLOAT_EQ(c[0].detection.score, 4.0f);
  // Above B's IoU, and with member voting off, A stays where it was found.
  for (float off : {0.9f, 0.f}) {
    params.member_vote_iou = off;
    c = start;
    ASSERT_EQ(fuse_by_agreement(c.data(), 3, own, 2, params, scratch.data()), 1);
    EXPECT_EQ(c[0].detection.box.x, 100.f) << off;
  }
}

TEST(AgreementFusion, BoxVotingClipsNonPositiveWeights) {
  const NmsParams own[2] = {greedy_min(), greedy_min()};
  std::vector<std::uint8_t> scratch(2);
  AgreementParams vote{0.3f, 0.5f, true};
  // A kept box scoring below 0 takes the positive opinion's place (almost all of it).
  std::vector<Candidate> a = {make(0, Box{100, 100, 50, 50}, -1.0f, 0), make(1, Box{110, 100, 60, 60}, 4.0f, 1)};
  ASSERT_EQ(fuse_by_agreement(a.data(), 2, own, 2, vote, scratch.data()), 1);
  EXPECT_NEAR(a[0].detection.box.x, 100.0 + 10.0 * 2 / 2.001, 1e-4);
  EXPECT_FLOAT_EQ(a[0].detection.score, 1.0f);
  // A negative opinion lowers the score and does not move the box.
  std::vector<Candidate> b = {make(0, Box{100, 100, 50, 50}, 3.0f, 0), make(1, Box{110, 100, 60, 60}, -2.0f, 1)};
  ASSERT_EQ(fuse_by_agreement(b.data(), 2, own, 2, vote, scratch.data()), 1);
  EXPECT_FLOAT_EQ(b[0].detection.box.x, 100.f);
  EXPECT_FLOAT_EQ(b[0].detection.box.w, 50.f);
  EXPECT_FLOAT_EQ(b[0].detection.score, 2.0f);
  // Without voting the same opinion leaves the box where it was.
  std::vector<Candidate> d = {make(0, Box{100, 100, 50, 50}, 3.0f, 0), make(1, Box{110, 100, 60, 60}, 4.0f, 1)};
  ASSERT_EQ(fuse_by_agreement(d.data(), 2, own, 2, AgreementParams{0.3f, 0.5f}, scratch.data()), 1);
  EXPECT_FLOAT_EQ(d[0].detection.box.x, 100.f);
  EXPECT_FLOAT_EQ(d[0].detection.score, 5.0f);
}

}  // namespace
}  // namespace ubd
