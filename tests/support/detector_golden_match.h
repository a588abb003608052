// Shared by the detector golden tests: reading the toolbox's reference detections and the
// matching rule of issue 3 — every reference box found (IoU >= 0.95, score within 1%
// relative), no unmatched box scoring above the lowest reference score.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/box.h"

namespace ubd::test {

constexpr double kMinIou = 0.95;
constexpr double kMaxScoreRelError = 0.01;

// "x y w h score" per line, '#' comments (golden/detections_*.txt).
inline std::vector<Detection> read_reference_txt(const std::string& path) {
  std::vector<Detection> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    Detection d;
    if (s >> d.box.x >> d.box.y >> d.box.w >> d.box.h >> d.score) out.push_back(d);
  }
  return out;
}

// "image,x,y,w,h,score" with a header (golden/pennfudan_dev/acfinria_detections.csv), by image.
inline std::map<std::string, std::vector<Detection>> read_reference_csv(const std::string& path) {
  std::map<std::string, std::vector<Detection>> out;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream s(line);
    std::string image;
    Detection d;
    if (s >> image >> d.box.x >> d.box.y >> d.box.w >> d.box.h >> d.score) out[image].push_back(d);
  }
  return out;
}

inline double iou(const Box& a, const Box& b) {
  const double iw = std::min(a.x + a.w, b.x + b.w) - std::max(a.x, b.x);
  const double ih = std::min(a.y + a.h, b.y + b.h) - std::max(a.y, b.y);
  if (iw <= 0 || ih <= 0) return 0;
  const double inter = iw * ih;
  return inter / (double(a.w) * a.h + double(b.w) * b.h - inter);
}

struct GoldenMatch {
  int references = 0;
  int found = 0;      // references matched within both tolerances
  int box_found = 0;  // references with a detection at IoU >= kMinIou (any score)
  int detections = 0;
  int extra_above_lowest = 0;    // unmatched detections scoring above the lowest reference
  double worst_iou = 1.0;        // over matched references
  double worst_score_rel = 0.0;  // over matched references
  std::vector<std::string> problems;
  bool ok() const { return found == references && extra_above_lowest == 0; }
};

// One-to-one: references in decreasing score, each takes the unused detection of highest IoU.
inline GoldenMatch match_golden(const std::vector<Detection>& reference, const std::vector<Detection>& got) {
  GoldenMatch m;
  m.references = static_cast<int>(reference.size());
  m.detections = static_cast<int>(got.size());
  std::vector<int> order(reference.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return reference[a].score > reference[b].score; });
  std::vector<bool> used(got.size(), false);
  float lowest = reference.empty() ? INFINITY : reference[0].score;
  for (int r : order) {
    const Detection& ref = reference[static_cast<std::size_t>(r)];
    lowest = std::min(lowest, ref.score);
    int best = -1;
    double best_iou = 0;
    for (std::size_t j = 0; j < got.size(); ++j) {
      if (used[j]) continue;
      const double o = iou(ref.box, got[j].box);
      if (o > best_iou) best_iou = o, best = static_cast<int>(j);
    }
    char buf[200];
    if (best < 0 || best_iou < kMinIou) {
      std::snprintf(buf, sizeof buf, "reference %.1f %.1f %.1f %.1f (%.3f): best IoU %.3f", ref.box.x, ref.box.y,
                    ref.box.w, ref.box.h, ref.score, best_iou);
      m.problems.push_back(buf);
      continue;
    }
    const double rel = std::fabs(got[best].score - ref.score) / std::fabs(ref.score);
    used[static_cast<std::size_t>(best)] = true;
    ++m.box_found;
    m.worst_iou = std::min(m.worst_iou, best_iou);
    m.worst_score_rel = std::max(m.worst_score_rel, rel);
    if (rel > kMaxScoreRelError) {
      std::snprintf(buf, sizeof buf, "reference score %.4f, engine %.4f (rel %.4f)", ref.score, got[best].score, rel);
      m.problems.push_back(buf);
      continue;
    }
    ++m.found;
  }
  for (std::size_t j = 0; j < got.size(); ++j) {
    if (used[j] || got[j].score <= lowest) continue;
    ++m.extra_above_lowest;
    char buf[160];
    std::snprintf(buf, sizeof buf, "extra box %.1f %.1f %.1f %.1f score %.3f > lowest reference %.3f", got[j].box.x,
                  got[j].box.y, got[j].box.w, got[j].box.h, got[j].score, lowest);
    m.problems.push_back(buf);
  }
  return m;
}

// The portable arithmetic's rule (issue 16), over a set of images: at least 99% of the
// reference boxes found (IoU >= 0.95, score within 1%), and unmatched detections scoring
// above their image's lowest reference at most 1% of the reference count.
constexpr double kPortableMinFound = 0.99;
constexpr double kPortableMaxExtra = 0.01;
struct MatchTotals {
  int images = 0, references = 0, found = 0, box_found = 0, extra_above_lowest = 0;
  void add(const GoldenMatch& m) {
    ++images;
    references += m.references;
    found += m.found;
    box_found += m.box_found;
    extra_above_lowest += m.extra_above_lowest;
  }
  double found_share() const { return references > 0 ? double(found) / references : 1.0; }
  double box_share() const { return references > 0 ? double(box_found) / references : 1.0; }
  double extra_share() const { return references > 0 ? double(extra_above_lowest) / references : 0.0; }
  bool within_portable_rule() const { return found_share() >= kPortableMinFound && extra_share() <= kPortableMaxExtra; }
};

inline std::string describe(const MatchTotals& t) {
  char buf[260];
  std::snprintf(buf, sizeof buf,
                "%d images: %d/%d reference boxes found (%.2f%%; %.2f%% at IoU >= 0.95 whatever "
                "the score), %d extra above the lowest reference (%.2f%%)",
                t.images, t.found, t.references, 100 * t.found_share(), 100 * t.box_share(), t.extra_above_lowest,
                100 * t.extra_share());
  return buf;
}

inline std::string describe(const GoldenMatch& m) {
  std::ostringstream s;
  s << m.found << "/" << m.references << " reference boxes found, " << m.detections << " detections, "
    << m.extra_above_lowest << " extra above the lowest reference; worst IoU " << m.worst_iou << ", worst score error "
    << m.worst_score_rel * 100 << "%";
  for (const std::string& p : m.problems) s << "\n    " << p;
  return s.str();
}

}  // namespace ubd::test
