#include "models/eval/evaluation.h"

#include <algorithm>
#include <cstdio>

#include "engine/core/upper_body.h"
#include "models/common/plot.h"
#include "models/eval/ignore_regions.h"
#include "models/eval/matching.h"

namespace ubd::eval {
namespace {
constexpr double kPlotFppiMin = 1e-3, kPlotFppiMax = 10.0;
constexpr double kPlotMissMin = 0.05, kPlotMissMax = 1.0;
}  // namespace

std::vector<std::vector<Box>> upper_body_truth(const std::vector<AnnotatedImage>& images) {
  std::vector<std::vector<Box>> t(images.size());
  for (std::size_t i = 0; i < images.size(); ++i)
    for (const auto& p : images[i].persons) t[i].push_back(person_upper_body(p));
  return t;
}

DetectorScore score_detector(const std::string& name, const std::vector<std::vector<Detection>>& per_image,
                             const std::vector<std::vector<Box>>& truth, const std::vector<std::vector<Box>>& ignore,
                             double iou) {
  DetectorScore s;
  s.name = name;
  std::vector<MatchedDetection> pooled;
  int gt = 0;
  const std::vector<Detection> none;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    gt += static_cast<int>(truth[i].size());
    const auto& dets = i < per_image.size() ? per_image[i] : none;
    std::vector<MatchedDetection> m = match_detections(dets, truth[i], iou);
    if (i < ignore.size()) mark_ignored(dets, ignore[i], &m);
    std::vector<PersonMatch> persons(truth[i].size());
    for (std::size_t g = 0; g < truth[i].size(); ++g) {
      persons[g].image = static_cast<int>(i);
      persons[g].person = static_cast<int>(g);
      persons[g].truth = truth[i][g];
    }
    for (const auto& d : m) {
      s.ignored += d.ignored ? 1 : 0;
      if (d.truth < 0) continue;
      PersonMatch& p = persons[static_cast<std::size_t>(d.truth)];
      p.found = true;
      p.box = dets[static_cast<std::size_t>(d.detection)].box;
      p.score = d.score;
      p.iou = intersection_over_union(p.box, p.truth);
    }
    s.persons.insert(s.persons.end(), persons.begin(), persons.end());
    pooled.insert(pooled.end(), m.begin(), m.end());
  }
  s.detections = static_cast<int>(pooled.size());
  const int images = static_cast<int>(truth.size());
  s.curve = miss_rate_curve(pooled, gt, images);
  s.lamr = log_average_miss_rate(s.curve);
  s.mr_at_0_1 = miss_rate_at(s.curve, 0.1);
  s.mr_at_1 = miss_rate_at(s.curve, 1.0);
  s.score_at_1_fppi = score_at(s.curve, 1.0);
  // Without ignore regions: the same matches, every unmatched detection a false positive.
  for (auto& d : pooled) d.ignored = false;
  s.curve_no_ignore = miss_rate_curve(std::move(pooled), gt, images);
  s.lamr_no_ignore = log_average_miss_rate(s.curve_no_ignore);
  s.mr_at_1_no_ignore = miss_rate_at(s.curve_no_ignore, 1.0);
  return s;
}

bool write_mr_fppi_plot(const std::vector<DetectorScore>& scores, const std::string& title, const std::string& png_path,
                        std::string* error) {
  plot::LineChart chart;
  chart.title = title;
  chart.x_label = "false positives per image (detections in ignore regions dropped)";
  chart.y_label = "miss rate";
  chart.log_x = chart.log_y = true;
  chart.x_min = kPlotFppiMin;
  chart.x_max = kPlotFppiMax;
  chart.y_min = kPlotMissMin;
  chart.y_max = kPlotMissMax;
  chart.x_ticks = {1e-3, 1e-2, 1e-1, 1, 10};
  chart.y_ticks = {0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.64, 0.8, 1};
  for (const auto& s : scores) {
    plot::Series series;
    char label[160];
    std::snprintf(label, sizeof label, "%.1f%% %s", 100 * s.lamr, s.name.c_str());
    series.label = label;
    // Staircase from the left edge: miss 1 until the first detection, clipped to the axes.
    double prev_miss = 1.0;
    series.x.push_back(kPlotFppiMin);
    series.y.push_back(1.0);
    for (std::size_t i = 0; i < s.curve.fppi.size(); ++i) {
      const double f = std::max(s.curve.fppi[i], kPlotFppiMin);
      const double m = std::max(s.curve.miss_rate[i], kPlotMissMin);
      if (f > kPlotFppiMax) break;
      if (m == prev_miss && i + 1 < s.curve.fppi.size()) continue;
      series.x.push_back(f);
      series.y.push_back(prev_miss);
      series.x.push_back(f);
      series.y.push_back(m);
      prev_miss = m;
    }
    const double last_f = s.curve.fppi.empty() ? kPlotFppiMin : std::min(s.curve.fppi.back(), kPlotFppiMax);
    series.x.push_back(std::max(last_f, kPlotFppiMin));
    series.y.push_back(prev_miss);
    chart.series.push_back(std::move(series));
  }
  return plot::write_line_chart(chart, png_path, error);
}

namespace {
std::string percent(double v) {
  char b[16];
  std::snprintf(b, sizeof b, "%.1f%%", 100 * v);
  return b;
}
}  // namespace

std::string summary_table_markdown(const std::vector<DetectorScore>& scores, const std::vector<View>& views) {
  std::vector<std::string> names;
  for (const auto& s : scores)
    if (std::find(names.begin(), names.end(), s.name) == names.end()) names.push_back(s.name);
  std::string t = "| detector |";
  std::string rule = "|---|";
  for (View v : views) {
    t += std::string(" ") + view_name(v) + " view LAMR | " + view_name(v) + " (no ignore) |";
    rule += "---|---|";
  }
  t += "\n" + rule + "\n";
  for (const auto& n : names) {
    t += "| " + n + " |";
    for (View v : views) {
      const auto it = std::find_if(scores.begin(), scores.end(),
                                   [&](const DetectorScore& s) { return s.name == n && s.view == v; });
      t += it == scores.end() ? " - | - |" : " " + percent(it->lamr) + " | " + percent(it->lamr_no_ignore) + " |";
    }
    t += "\n";
  }
  return t;
}

std::string view_table_markdown(const std::vector<DetectorScore>& scores, View view) {
  std::string t =
      "| detector | LAMR | LAMR no ignore | MR@0.1 FPPI | MR@1 FPPI | MR@1 no ignore | ignored dets | ms/image | "
      "box mapping |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : scores) {
    if (s.view != view) continue;
    char ms[32] = "-";
    if (s.ms_per_image > 0) std::snprintf(ms, sizeof ms, "%.1f", s.ms_per_image);
    t += "| " + s.name + " | " + percent(s.lamr) + " | " + percent(s.lamr_no_ignore) + " | " + percent(s.mr_at_0_1) +
         " | " + percent(s.mr_at_1) + " | " + percent(s.mr_at_1_no_ignore) + " | " + std::to_string(s.ignored) + " | " +
         ms + " | " + (s.mapping.empty() ? "none" : s.mapping) + " |\n";
  }
  return t;
}

}  // namespace ubd::eval
