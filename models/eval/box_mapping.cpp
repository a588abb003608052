#include "models/eval/box_mapping.h"

#include <algorithm>
#include <cstdio>

#include "engine/core/upper_body.h"
#include "models/eval/matching.h"

namespace ubd::eval {
namespace {

constexpr double kVoteIou = 0.3;  // loose: the guess may be off before the first fit
constexpr int kFitIterations = 4;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

std::string BoxMapping::describe() const {
  char buf[96];
  std::snprintf(buf, sizeof buf, "side %.3fh, top y%+.3fh, cx%+.3fw", side_per_h, top_per_h, dx_per_w);
  return buf;
}

BoxMapping full_body_mapping() { return BoxMapping{kUpperBodySidePerHeight, 0.0, 0.0}; }
BoxMapping identity_mapping() { return BoxMapping{1.0, 0.0, 0.0}; }

Box apply_mapping(const BoxMapping& m, const Box& b) {
  return map_to_upper_body(b, UpperBodyMapping{m.side_per_h, m.top_per_h, m.dx_per_w});
}

std::vector<Detection> apply_mapping(const BoxMapping& m, const std::vector<Detection>& d) {
  std::vector<Detection> out(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) out[i] = Detection{apply_mapping(m, d[i].box), d[i].score};
  return out;
}

BoxMapping fit_box_mapping(const std::vector<std::vector<Detection>>& detections,
                           const std::vector<std::vector<Box>>& truth, const BoxMapping& guess, int* votes) {
  BoxMapping m = guess;
  int last_votes = 0;
  for (int it = 0; it < kFitIterations; ++it) {
    std::vector<double> side, top, dx;
    for (std::size_t i = 0; i < detections.size() && i < truth.size(); ++i) {
      for (const auto& d : detections[i]) {
        const Box mapped = apply_mapping(m, d.box);
        double best = kVoteIou;
        const Box* hit = nullptr;
        for (const auto& g : truth[i]) {
          const double o = intersection_over_union(mapped, g);
          if (o > best) best = o, hit = &g;
        }
        if (hit == nullptr || d.box.h <= 0 || d.box.w <= 0) continue;
        side.push_back(hit->h / d.box.h);
        top.push_back((hit->y - d.box.y) / d.box.h);
        dx.push_back((hit->x + 0.5 * hit->w - d.box.x - 0.5 * d.box.w) / d.box.w);
      }
    }
    last_votes = static_cast<int>(side.size());
    if (side.empty()) break;
    m = BoxMapping{median(side), median(top), median(dx)};
  }
  if (votes) *votes = last_votes;
  return m;
}

}  // namespace ubd::eval
