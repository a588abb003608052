// `ubd-offline eval-detect`: MR-FPPI evaluation of ubd blobs, OpenCV peers and precomputed detection
// lists on a PASCAL-annotated image set, against upper-body squares (DESIGN.md section 6).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/cli/command.h"
#include "engine/cli/option_reader.h"
#include "engine/cli/output_file.h"
#include "engine/cli/progress.h"
#include "engine/cli/text_options.h"
#include "engine/cli/number_text.h"
#include "models/eval/annotation.h"
#include "models/eval/box_mapping.h"
#include "models/eval/detection_csv.h"
#include "models/eval/evaluation.h"
#include "models/eval/ignore_regions.h"
#include "models/eval/localisation.h"
#include "models/eval/peer_detectors.h"
#include "models/eval/peer_runner.h"
#include "models/eval/robot_view.h"
#include "models/eval/ubd_blob_source.h"
#include "models/eval/view_scoring.h"

namespace {
namespace fs = std::filesystem;
using namespace ubd::eval;

constexpr const char* kUsage =
    "usage: ubd-offline eval-detect --data DIR [options]\n"
    "  --data DIR              PASCAL v1.00 set: DIR/Annotation/*.txt (+ list.txt), images in DIR/PNGImages\n"
    "  --views LIST            comma list of full,robot (default both): robot = each image cut at row\n"
    "                          ceil(max over its people of top + 0.5 h); every detector runs on the cut image\n"
    "  --ignore CSV            ignore regions image,x,y,w,h,kind (default DIR/ignore_upper_bodies.csv if\n"
    "                          present); LAMR is reported with and without them\n"
    "  --model NAME=BLOB[@full|@upper]  a detector blob run by the engine; ubd's own blobs give\n"
    "                          upper-body squares already, @full marks a pedestrian model (AcfInria)\n"
    "  --detections NAME=CSV[@full|@upper]  precomputed image,x,y,w,h,score lists on the full images;\n"
    "                          @full/@upper: pedestrian/upper-body boxes, mapped by a mapping fitted on DIR\n"
    "  --robot-detections NAME=CSV[@full|@upper]  the same, computed on the robot-view (cut) images\n"
    "  --peers LIST            comma list of haar,hog,dpm (or all)\n"
    "  --haar XML --dpm-model XML   peer models (defaults: opencv-data cascade, shared/data/peers)\n"
    "  --cache DIR             keep peer detections (CSV) and timings here per view and reuse them\n"
    "  --plot PNG              MR-FPPI plots, one per view: PNG with _full / _robot before the extension\n"
    "  --table MD              the tables (printed in any case)\n"
    "  --matches CSV           per detector, view and annotated person: the matched detection (or none)\n"
    "  --title TEXT            plot title (the view is appended)\n"
    "  --iou X                 match a detection to a person at IoU > X (default 0.5, PASCAL's; a lower X\n"
    "                          shows how much of the miss rate is localisation)\n";

struct NamedPath {
  std::string name, path;
  BoxKind boxes = BoxKind::kSquare;
};

bool split_named(const std::string& arg, NamedPath* out) {
  const std::size_t eq = arg.find('=');
  if (eq == std::string::npos || eq == 0) return false;
  out->name = arg.substr(0, eq);
  out->path = arg.substr(eq + 1);
  const std::size_t at = out->path.rfind('@');
  if (at != std::string::npos) {
    const std::string kind = out->path.substr(at + 1);
    if (kind != "full" && kind != "upper") return false;
    out->boxes = kind == "full" ? BoxKind::kPedestrian : BoxKind::kUpperBody;
    out->path = out->path.substr(0, at);
  }
  return true;
}

std::string base_name(const std::string& p) { return fs::path(p).filename().string(); }

PerImage by_image(const DetectionsByImage& d, const std::vector<AnnotatedImage>& set) {
  PerImage out(set.size());
  for (std::size_t i = 0; i < set.size(); ++i) {
    auto it = d.find(base_name(set[i].image_path));
    if (it != d.end()) out[i] = it->second;
  }
  return out;
}

std::string plot_path_for(const std::string& png, View v) {
  const fs::path p(png);
  return (p.parent_path() / (p.stem().string() + "_" + view_name(v) + p.extension().string())).string();
}

std::string view_title(const std::string& title, View v) {
  return title + (v == View::kFull ? ", full view" : ", robot view (cut below the lowest waist)");
}

int run_eval_detect(int argc, char** argv) {
  std::string data, plot_path, table_path, matches_path, cache, ignore_path, title = "Upper bodies, Penn-Fudan dev";
  std::string views_list = "full,robot";
  std::string haar_xml = kDefaultHaarUpperBody, dpm_xml = "/work/shared/data/peers/inriaperson.xml";
  std::vector<NamedPath> models, lists, robot_lists;
  std::vector<std::string> peers;
  double iou = kPascalIou;
  const ubd::cli::TextOption text_options[] = {
      {"--data", &data},      {"--views", &views_list},  {"--ignore", &ignore_path},
      {"--haar", &haar_xml},  {"--dpm-model", &dpm_xml}, {"--cache", &cache},
      {"--plot", &plot_path}, {"--table", &table_path},  {"--matches", &matches_path},
      {"--title", &title}};
  ubd::cli::OptionReader args("eval-detect", argc, argv);
  while (args.next()) {
    const std::string& a = args.option();
    NamedPath np;
    if (a == "--help" || a == "-h") {
      std::printf("%s", kUsage);
      return 0;
    } else if (std::string* slot = ubd::cli::text_option_slot(text_options, a)) {
      *slot = args.value();
    } else if (a == "--model" || a == "--detections" || a == "--robot-detections") {
      if (!split_named(args.value(), &np)) {
        std::fprintf(stderr, "eval-detect: %s expects NAME=PATH[@full|@upper]\n", a.c_str());
        return 2;
      }
      (a == "--model" ? models : a == "--detections" ? lists : robot_lists).push_back(np);
    } else if (a == "--iou") {
      const std::string v = args.value();
      // Open interval: 0 would match every overlap, 1 nothing.
      if (!ubd::cli::parse_double(v, &iou, 1e-9, 1 - 1e-9)) {
        std::fprintf(stderr, "eval-detect: --iou %s: expected a number in (0, 1)\n", v.c_str());
        return 2;
      }
    } else if (a == "--peers") {
      const std::string v = args.value();
      std::vector<std::string> names;
      if (!ubd::cli::parse_name_list(v == "all" ? "haar,hog,dpm" : v, &names)) {
        std::fprintf(stderr, "eval-detect: --peers needs a comma list without empty items, got '%s'\n", v.c_str());
        return 2;
      }
      peers.insert(peers.end(), names.begin(), names.end());
    } else {
      std::fprintf(stderr, "eval-detect: unknown option %s\n%s", a.c_str(), kUsage);
      return 2;
    }
  }
  if (data.empty()) {
    std::fprintf(stderr, "%s", kUsage);
    return 2;
  }
  std::string error;
  std::vector<View> views;
  if (!parse_views(views_list, &views, &error)) {
    std::fprintf(stderr, "eval-detect: --views: %s\n", error.c_str());
    return 2;
  }
  std::vector<AnnotatedImage> set;
  if (!read_pascal_dataset(data, &set, &error)) {
    std::fprintf(stderr, "eval-detect: %s\n", error.c_str());
    return 1;
  }
  const auto truth = upper_body_truth(set);
  int gt = 0;
  for (const auto& t : truth) gt += static_cast<int>(t.size());
  std::fprintf(stderr, "%zu images, %d annotated people\n", set.size(), gt);

  if (ignore_path.empty() && fs::exists(fs::path(data) / "ignore_upper_bodies.csv"))
    ignore_path = (fs::path(data) / "ignore_upper_bodies.csv").string();
  IgnoreRegionsByImage regions;
  if (!ignore_path.empty()) {
    if (!read_ignore_regions(ignore_path, &regions, &error)) {
      std::fprintf(stderr, "eval-detect: %s\n", error.c_str());
      return 1;
    }
    std::size_t n = 0;
    for (const auto& [image, r] : regions) n += r.size();
    std::fprintf(stderr, "%zu ignore regions in %zu images (%s)\n", n, regions.size(), ignore_path.c_str());
  }
  std::vector<std::vector<std::vector<ubd::Box>>> ignore_by_view;
  for (View v : views) ignore_by_view.push_back(ignore_regions_in_view(regions, set, v));

  std::vector<DetectorSource> sources;
  for (const auto& m : models) {
    const std::string path = m.path;
    sources.push_back(DetectorSource{m.name,
                                     m.boxes,
                                     {View::kFull, View::kRobot},
                                     [&set, path](View v, PerImage* d, double* ms, std::string* err) {
                                       return run_blob_over_set(path, set, v, d, ms, err);
                                     }});
  }
  // Precomputed lists: one entry per name, in the views a list was given for.
  std::vector<std::pair<std::string, std::map<View, NamedPath>>> list_sets;
  for (int robot = 0; robot < 2; ++robot)
    for (const auto& l : robot ? robot_lists : lists) {
      auto it = std::find_if(list_sets.begin(), list_sets.end(), [&](const auto& p) { return p.first == l.name; });
      if (it == list_sets.end()) it = list_sets.insert(list_sets.end(), {l.name, {}});
      it->second[robot ? View::kRobot : View::kFull] = l;
    }
  for (const auto& [name, by_view] : list_sets) {
    DetectorSource e{name, by_view.begin()->second.boxes, {}, nullptr};
    for (const auto& [v, l] : by_view) e.views.push_back(v);
    const auto files = by_view;
    e.run = [&set, files](View v, PerImage* d, double* ms, std::string* err) {
      DetectionsByImage read;
      if (!read_detection_csv(files.at(v).path, &read, err)) return false;
      *d = by_image(read, set);
      *ms = 0;
      return true;
    };
    sources.push_back(std::move(e));
  }
  std::vector<std::unique_ptr<PeerDetector>> peer_objects;
  for (const auto& p : peers) {
    std::unique_ptr<PeerDetector> peer;
    if (p == "haar") peer = make_haar_upper_body(haar_xml, &error);
    else if (p == "hog") peer = make_hog_people(&error);
    else if (p == "dpm") peer = make_dpm_person(dpm_xml, &error);
    else error = "unknown peer '" + p + "' (haar, hog, dpm)";
    if (!peer) {
      std::fprintf(stderr, "eval-detect: %s\n", error.c_str());
      return 1;
    }
    PeerDetector* raw = peer.get();
    sources.push_back(DetectorSource{raw->name(),
                                     raw->full_body() ? BoxKind::kPedestrian : BoxKind::kUpperBody,
                                     {View::kFull, View::kRobot},
                                     [&set, &data, &cache, raw](View v, PerImage* d, double* ms, std::string* err) {
                                       DetectionsByImage found;
                                       if (!run_peer_over_set(*raw, set, data, v, cache, &found, ms, err)) return false;
                                       *d = by_image(found, set);
                                       return true;
                                     }});
    peer_objects.push_back(std::move(peer));
  }

  std::vector<DetectorScore> scores;
  for (const auto& e : sources) {
    if (!score_in_views(e, views, truth, ignore_by_view, &scores, &error, iou)) {
      std::fprintf(stderr, "eval-detect: %s: %s\n", e.name.c_str(), error.c_str());
      return 1;
    }
  }
  std::string table = "LAMR with ignore regions (targets) and without";
  if (iou != kPascalIou) {
    char stated[64];
    std::snprintf(stated, sizeof stated, " (matched at IoU > %g, not PASCAL's 0.5)", iou);
    table += stated;
  }
  table += ":\n\n" + summary_table_markdown(scores, views);
  for (View v : views) table += std::string("\n") + view_name(v) + " view:\n\n" + view_table_markdown(scores, v);
  table += "\nLocalisation of matched detections against the ground-truth square (mean ± sd):\n\n" +
           localisation_table_markdown(scores);
  std::printf("%s", table.c_str());
  if (!table_path.empty() && !ubd::cli::write_file_atomically(table_path, table, &error)) {
    std::fprintf(stderr, "eval-detect: --table: %s\n", error.c_str());
    return 1;
  }
  if (!matches_path.empty() && !write_matches_csv(matches_path, scores, set, &error)) {
    std::fprintf(stderr, "eval-detect: %s\n", error.c_str());
    return 1;
  }
  // Every plot lists the detectors in the order of their LAMR in the first view, so that a
  // detector keeps its colour from one view's plot to the other's.
  std::vector<DetectorScore> plot_order = scores;
  auto first_view_lamr = [&](const DetectorScore& x) {
    for (const auto& s : scores)
      if (s.name == x.name && s.view == views.front()) return s.lamr;
    return 2.0;  // not scored in the first view: last
  };
  std::stable_sort(plot_order.begin(), plot_order.end(),
                   [&](const auto& a, const auto& b) { return first_view_lamr(a) < first_view_lamr(b); });
  for (View v : views) {
    if (plot_path.empty()) break;
    std::vector<DetectorScore> in_view;
    for (const auto& s : plot_order)
      if (s.view == v) in_view.push_back(s);
    if (!write_mr_fppi_plot(in_view, view_title(title, v), plot_path_for(plot_path, v), &error)) {
      std::fprintf(stderr, "eval-detect: %s\n", error.c_str());
      return 1;
    }
  }
  return 0;
}

}  // namespace

// Registered by hand rather than with UBD_COMMAND: the macro stringifies an identifier and the
// command name has a hyphen.
static const int kEvalDetectRegistered = ubd::cli::register_command(
    "eval-detect", "MR-FPPI evaluation (LAMR) of detector blobs and OpenCV peers", run_eval_detect);
