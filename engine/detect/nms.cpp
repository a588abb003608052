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
  for (int i = 0; i < n; ++i) {
    if (suppressed[i]) continue;
    for (int j = i + 1; j < n; ++j) {
      if (suppressed[j]) continue;
      if (params.across_members_only && candidates[i].detection.member == candidates[j].detection.member) continue;
      if (box_overlap(candidates[i].detection.*compared, candidates[j].detection.*compared, params.overlap_kind) >
          params.overlap)
        suppressed[j] = 1;
    }
  }
  int kept = 0;
  for (int i = 0; i < n; ++i)
    if (!suppressed[i]) candidates[kept++] = candidates[i];
  return kept;
}

}  // namespace ubd
