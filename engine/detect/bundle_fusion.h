// Agreement fusion of a bundle's members (bundle_format.h, Fusion::kAgreement), as a pure
// function over the detector's candidate array so that it can be tested on hand-made boxes.
//
// Why: a full-body model localises people well wherever their legs are in view and is blind
// where the frame cuts them; an upper-body model finds cut people but also fires on heads and
// chests at the wrong scale. One NMS over both models' raw windows lets such a mis-scaled
// upper-body window suppress a well-placed full-body box. Agreement fusion first lets each
// member settle its own windows (its own NMS on its own boxes), then treats a later member's
// box that overlaps an earlier member's box as a second opinion on the same person: the
// earlier box keeps its place and gains agree_weight x the later score; the later box goes.
// Boxes only one member found stay as they are. Member order is the priority order.
//
// Box voting (optional): members disagree on place and scale more than on whether a person is
// there (a head-and-chest square 0.6x the true one scores like the true one), so with box_vote
// the second opinion also pulls the earlier box toward its own square: the new box is the
// average of the two weighted by the earlier box's score so far and the share added to it
// (each clipped at 0, a non-positive box takes the opinion's place). The running score is the
// running weight, so no per-box state beyond the candidate is needed. detection.source (the
// member's own window) is left as it was found by the member's NMS (which, with member_vote_iou,
// has already moved it to its own windows' weighted place).
//
// USAGE
//   // candidates[0, count): every member's windows (member index in detection.member,
//   // its own box in detection.source, the mapped square in detection.box, calibrated score)
//   int kept = fuse_by_agreement(candidates, count, member_nms, member_count, fusion, scratch);
//   // candidates[0, kept): member order, each member's kept boxes by score; then the bundle NMS.
#pragma once

#include <cstdint>

#include "engine/detect/nms.h"

namespace ubd {

// Members the fusion handles (a bundle's maximum; bit 7 of the scratch byte is a flag).
constexpr int kMaxFusedMembers = 4;

struct AgreementParams {
  float iou = 0.3f;       // IoU of two mapped squares that makes them the same person
  float weight = 0.5f;    // share of the later member's score added to the earlier box
  bool box_vote = false;  // see "Box voting" above
  // Box voting inside each member's own NMS (NmsParams::vote_iou; 0 = off): each member's kept
  // box first takes the score-weighted place of its own windows around it.
  float member_vote_iou = 0.f;
};

// member_nms[m]: member m's own NMS (applied to detection.source). scratch: >= count bytes.
// Candidates' order keys must be unique (the detector's are: member, level, column, row).
// Returns the number of fused candidates left at the front of `candidates`. No allocation.
int fuse_by_agreement(Candidate* candidates, int count, const NmsParams* member_nms, int member_count,
                      const AgreementParams& params, std::uint8_t* scratch);

}  // namespace ubd
