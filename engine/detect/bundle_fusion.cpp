#include "engine/detect/bundle_fusion.h"

#include <algorithm>
#include <utility>

namespace ubd {
namespace {

// NMS of one member's windows on the member's own boxes (its NMS was tuned on them, and the
// mapping to squares may change which of two boxes is the smaller one).
int member_nms(Candidate* first, int count, const NmsParams& params, float vote_iou, std::uint8_t* scratch) {
  NmsParams own = params;
  own.boxes = NmsBoxes::kSource;
  own.vote_iou = vote_iou;
  return non_max_suppression(first, count, own, scratch);
}

// Moves `into`'s box toward `opinion` by the weights of box voting (bundle_fusion.h).
void vote(const Box& opinion, float share, Detection* into) {
  constexpr double kLeastWeight = 1e-3;  // a box scoring <= 0 still has a place to move from
  const double held = std::max(static_cast<double>(into->score), kLeastWeight);
  const double added = std::max(static_cast<double>(share), 0.0);
  const double t = added / (held + added);
  Box& b = into->box;
  b.x = static_cast<float>(b.x + t * (opinion.x - b.x));
  b.y = static_cast<float>(b.y + t * (opinion.y - b.y));
  b.w = static_cast<float>(b.w + t * (opinion.w - b.w));
  b.h = static_cast<float>(b.h + t * (opinion.h - b.h));
}

}  // namespace

int fuse_by_agreement(Candidate* candidates, int count, const NmsParams* member_nms_params, int member_count,
                      const AgreementParams& params, std::uint8_t* scratch) {
  // Group by member, each group in scan order (std::sort, unlike stable_sort, never allocates;
  // order keys are unique, so the result is deterministic), then each member's NMS compacts
  // its group; groups are packed to the front one after another.
  std::sort(candidates, candidates + count, [](const Candidate& a, const Candidate& b) {
    if (a.detection.member != b.detection.member) return a.detection.member < b.detection.member;
    return a.order < b.order;
  });
  int begin[kMaxFusedMembers + 1] = {};
  int read = 0, write = 0;
  for (int m = 0; m < member_count && m < kMaxFusedMembers; ++m) {
    int end = read;
    while (end < count && candidates[end].detection.member == m) ++end;
    const int kept = member_nms(candidates + read, end - read, member_nms_params[m], params.member_vote_iou, scratch);
    std::move(candidates + read, candidates + read + kept, candidates + write);
    begin[m] = write;
    write += kept;
    read = end;
  }
  begin[std::min(member_count, kMaxFusedMembers)] = write;

  // scratch[i]: bit m set once box i has taken a second opinion from member m; bit 7: dropped.
  constexpr std::uint8_t kDropped = 0x80;
  std::fill(scratch, scratch + write, std::uint8_t{0});
  for (int m = 1; m < member_count && m < kMaxFusedMembers; ++m) {
    const std::uint8_t bit = static_cast<std::uint8_t>(1u << m);
    for (int j = begin[m]; j < begin[m + 1]; ++j) {  // by score: the strongest opinion goes first
      int best = -1;
      double best_iou = 0;
      for (int i = 0; i < begin[m]; ++i) {
        if (scratch[i] & (kDropped | bit)) continue;
        const double iou = box_overlap(candidates[i].detection.box, candidates[j].detection.box,
                                       detector_blob::NmsOverlap::kUnion);
        if (iou >= params.iou && iou > best_iou) best = i, best_iou = iou;
      }
      if (best < 0) continue;
      const float share = params.weight * candidates[j].detection.score;
      if (params.box_vote) vote(candidates[j].detection.box, share, &candidates[best].detection);
      candidates[best].detection.score += share;
      scratch[best] |= bit;
      scratch[j] |= kDropped;
    }
  }
  int kept = 0;
  for (int i = 0; i < write; ++i)
    if (!(scratch[i] & kDropped)) candidates[kept++] = candidates[i];
  return kept;
}

}  // namespace ubd
