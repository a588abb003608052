#include "engine/detect/nms.h"

#include <algorithm>

namespace ubd {

double box_overlap(const Box& a, const Box& b, detector_blob::NmsOverlap kind) {
  // In double, as the toolbox computes it: thresholds at 0.65 are decided the same way.
  const double iw = std::min(double(a.x) + a.w, double(b.x) + b.w) - std::max(double(a.x), double(b.x));
  if (iw <= 0) return 0;
  const double ih = std::min(double(a.y) + a.h, double(b.y) + b.h) - std::max(double(a.y), double(b.y));
  if (ih <= 0) return 0;
  const double inter = iw * ih;
  const double area_a = double(a.w) * a.h, area_b = double(b.w) * b.h;
  const double denominator = kind == detector_blob::NmsOverlap::kMin ? std::min(area_a, area_b)
                                                                     : area_a + area_b - inter;
  return denominator > 0 ? inter / denominator : 0;
}

namespace {

// Score-weighted sums of the boxes of one cluster (NmsParams::vote_iou).
class BoxVote {
 public:
  explicit BoxVote(const Detection& kept) { add(kept, std::max(static_cast<double>(kept.score), 1e-3)); }
  void add(const Detection& d) { add(d, std::max(static_cast<double>(d.score), 0.0)); }
  void write_to(Detection* kept) const {
    kept->box = mean(0);
    kept->source = mean(4);
  }

 private:
  void add(const Detection& d, double weight) {
    const Box* boxes[2] = {&d.box, &d.source};
    for (int k = 0; k < 2; ++k) {
      sum_[4 * k + 0] += weight * boxes[k]->x;
      sum_[4 * k + 1] += weight * boxes[k]->y;
      sum_[4 * k + 2] += weight * boxes[k]->w;
      sum_[4 * k + 3] += weight * boxes[k]->h;
    }
    weight_ += weight;
  }
  Box mean(int at) const {
    return Box{static_cast<float>(sum_[at] / weight_), static_cast<float>(sum_[at + 1] / weight_),
               static_cast<float>(sum_[at + 2] / weight_), static_cast<float>(sum_[at + 3] / weight_)};
  }
  double sum_[8] = {};
  double weight_ = 0;
};

}  // namespace

int non_max_suppression(Candidate* candidates, int count, const NmsParams& params, std::uint8_t* suppressed) {
  // Drop low scores first (stable compaction), then sort the rest.
  int n = 0;
  for (int i = 0; i < count; ++i)
    if (candidates[i].detection.score > params.score_threshold) candidates[n++] = candidates[i];
  // std::sort never allocates; the order key makes the comparison total, hence deterministic.
  std::sort(candidates, candidates + n, [](const Candidate& a, const Candidate& b) {
    if (a.detection.score != b.detection.score) return a.detection.score > b.detection.score;
    return a.order < b.order;
  });
  if (params.type == detector_blob::NmsType::kNone) return n;

  std::fill(suppressed, suppressed + n, std::uint8_t{0});
  Box Detection::*const compared = params.boxes == NmsBoxes::kSource ? &Detection::source : &Detection::box;
  const bool voting = params.vote_iou > 0.f;
  for (int i = 0; i < n; ++i) {
    if (suppressed[i]) continue;
    const Detection& kept = candidates[i].detection;
    BoxVote vote(kept);
    for (int j = i + 1; j < n; ++j) {
      if (suppressed[j]) continue;
      const Detection& other = candidates[j].detection;
      if (params.across_members_only && kept.member == other.member) continue;
      if (box_overlap(kept.*compared, other.*compared, params.overlap_kind) <= params.overlap) continue;
      suppressed[j] = 1;
      if (voting && box_overlap(kept.*compared, other.*compared, detector_blob::NmsOverlap::kUnion) >= params.vote_iou)
        vote.add(other);
    }
    // After the loop: the kept box's own place decided what it suppressed, as without voting.
    if (voting) vote.write_to(&candidates[i].detection);
  }
  int kept = 0;
  for (int i = 0; i < n; ++i)
    if (!suppressed[i]) candidates[kept++] = candidates[i];
  return kept;
}

}  // namespace ubd
