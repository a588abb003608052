#include "models/eval/view_scoring.h"

#include <algorithm>
#include <filesystem>

#include "models/eval/box_mapping.h"

namespace ubd::eval {

bool DetectorSource::has(View v) const { return std::find(views.begin(), views.end(), v) != views.end(); }

std::vector<std::vector<Box>> ignore_regions_in_view(const IgnoreRegionsByImage& regions,
                                                     const std::vector<AnnotatedImage>& set, View view) {
  std::vector<std::vector<Box>> out(set.size());
  for (std::size_t i = 0; i < set.size(); ++i) {
    const auto it = regions.find(std::filesystem::path(set[i].image_path).filename().string());
    if (it == regions.end()) continue;
    const int cut = robot_cut_row(set[i].persons);
    out[i] = view == View::kRobot && cut > 0 ? clip_to_rows(it->second, cut) : it->second;
  }
  return out;
}

bool score_in_views(const DetectorSource& source, const std::vector<View>& views,
                    const std::vector<std::vector<Box>>& truth,
                    const std::vector<std::vector<std::vector<Box>>>& ignore_by_view,
                    std::vector<DetectorScore>* scores, std::string* error, double iou) {
  BoxMapping mapping = identity_mapping();
  std::string mapping_text;
  PerImage fit_raw;
  double fit_ms = 0;
  const View fit_view = source.has(View::kFull) ? View::kFull : View::kRobot;
  const bool mapped = source.boxes != BoxKind::kSquare;
  if (mapped) {
    if (!source.run(fit_view, &fit_raw, &fit_ms, error)) return false;
    int votes = 0;
    mapping = fit_box_mapping(fit_raw, truth,
                              source.boxes == BoxKind::kPedestrian ? full_body_mapping() : identity_mapping(), &votes);
    mapping_text = mapping.describe() + " (fitted on the " + view_name(fit_view) + " view, " + std::to_string(votes) +
                   " votes)";
  }
  for (std::size_t vi = 0; vi < views.size(); ++vi) {
    const View v = views[vi];
    if (!source.has(v)) continue;
    PerImage raw;
    double ms = 0;
    if (mapped && v == fit_view) {
      raw = fit_raw, ms = fit_ms;  // already run for the fit
    } else if (!source.run(v, &raw, &ms, error)) {
      return false;
    }
    if (mapped)
      for (auto& d : raw) d = apply_mapping(mapping, d);
    DetectorScore s = score_detector(source.name, raw, truth, ignore_by_view[vi], iou);
    s.view = v;
    s.mapping = mapping_text;
    s.ms_per_image = ms;
    scores->push_back(std::move(s));
  }
  return true;
}

}  // namespace ubd::eval
