// `ubd-offline eval-detect`: MR-FPPI evaluation of ubd blobs, OpenCV peers and precomputed detection
// lists on a PASCAL-annotated image set, against upper-body squares (DESIGN.md section 6).
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "engine/cli/command.h"
#include "engine/cli/progress.h"
#include "models/eval/annotation.h"
#include "models/eval/box_mapping.h"
#include "models/eval/detection_csv.h"
#include "models/eval/evaluation.h"
#include "models/eval/peer_detectors.h"
#include "models/eval/ubd_blob_source.h"
#include "platform/clock.h"

namespace {
namespace fs = std::filesystem;
using namespace ubd::eval;

constexpr const char* kUsage =
    "usage: ubd-offline eval-detect --data DIR [options]\n"
    "  --data DIR              PASCAL v1.00 set: DIR/Annotation/*.txt (+ list.txt), images in DIR/PNGImages\n"
    "  --model NAME=BLOB[@full|@upper]  a detector blob run by the engine; ubd's own blobs give\n"
    "                          upper-body squares already, @full marks a pedestrian model (AcfInria)\n"
    "  --detections NAME=CSV[@full|@upper]  precomputed image,x,y,w,h,score lists; @full/@upper:\n"
    "                          pedestrian/upper-body boxes, mapped by a mapping fitted on DIR\n"
    "  --peers LIST            comma list of haar,hog,dpm (or all)\n"
    "  --haar XML --dpm-model XML   peer models (defaults: opencv-data cascade, shared/data/peers)\n"
    "  --cache DIR             keep peer detections (CSV) and timings here and reuse them\n"
    "  --plot PNG --table MD   outputs (the table is printed in any case)\n"
    "  --title TEXT            plot title\n";

struct NamedPath {
  std::string name, path, kind;
};

bool split_named(const std::string& arg, NamedPath* out) {
  const std::size_t eq = arg.find('=');
  if (eq == std::string::npos || eq == 0) return false;
  out->name = arg.substr(0, eq);
  out->path = arg.substr(eq + 1);
  const std::size_t at = out->path.rfind('@');
  if (at != std::string::npos) {
    out->kind = out->path.substr(at + 1);
    out->path = out->path.substr(0, at);
  }
  return true;
}

std::string slug(const std::string& s) {
  std::string o;
  for (char c : s) o += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(c)) : '_';
  return o;
}

std::string base_name(const std::string& p) { return fs::path(p).filename().string(); }

std::vector<std::vector<ubd::Detection>> by_image(const DetectionsByImage& d, const std::vector<AnnotatedImage>& set) {
  std::vector<std::vector<ubd::Detection>> out(set.size());
  for (std::size_t i = 0; i < set.size(); ++i) {
    auto it = d.find(base_name(set[i].image_path));
    if (it != d.end()) out[i] = it->second;
  }
  return out;
}

// Runs a peer over the set (or reads its cached detections); returns false on error.
bool run_peer(PeerDetector& peer, const std::vector<AnnotatedImage>& set, const std::string& cache,
              DetectionsByImage* dets, double* ms_per_image, std::string* error) {
  const std::string csv = cache.empty() ? "" : cache + "/" + slug(peer.name()) + ".csv";
  const std::string ms_file = cache.empty() ? "" : cache + "/" + slug(peer.name()) + ".ms";
  if (!csv.empty() && fs::exists(csv) && fs::exists(ms_file)) {
    std::ifstream(ms_file) >> *ms_per_image;
    std::fprintf(stderr, "%s: cached detections %s\n", peer.name().c_str(), csv.c_str());
    return read_detection_csv(csv, dets, error);
  }
  ubd::Progress progress(peer.name(), set.size());
  double total_ms = 0;
  for (const auto& img : set) {
    cv::Mat bgr = cv::imread(img.image_path, cv::IMREAD_COLOR);
    if (bgr.empty()) {
      *error = "cannot read image " + img.image_path;
      return false;
    }
    const double t0 = ubd::monotonic_ms();
    (*dets)[base_name(img.image_path)] = peer.detect(bgr);
    total_ms += ubd::monotonic_ms() - t0;
    progress.tick();
  }
  progress.done();
  *ms_per_image = total_ms / static_cast<double>(set.size());
  if (!csv.empty()) {
    fs::create_directories(cache);
    if (!write_detection_csv(csv, *dets, error)) return false;
    std::ofstream(ms_file) << *ms_per_image << "\n";
  }
  return true;
}

// Scores boxes that need mapping to the upper-body square, fitting the mapping on the set.
DetectorScore score_mapped(const std::string& name, const std::vector<std::vector<ubd::Detection>>& raw,
                           bool full_body, const std::vector<std::vector<ubd::Box>>& truth) {
  int votes = 0;
  const BoxMapping m = fit_box_mapping(raw, truth, full_body ? full_body_mapping() : identity_mapping(), &votes);
  std::vector<std::vector<ubd::Detection>> mapped(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) mapped[i] = apply_mapping(m, raw[i]);
  DetectorScore s = score_detector(name, mapped, truth);
  s.mapping = m.describe() + " (fitted, " + std::to_string(votes) + " votes)";
  return s;
}

int run_eval_detect(int argc, char** argv) {
  std::string data, plot_path, table_path, cache, title = "Upper bodies, Penn-Fudan dev";
  std::string haar_xml = kDefaultHaarUpperBody, dpm_xml = "/work/shared/data/peers/inriaperson.xml";
  std::vector<NamedPath> models, lists;
  std::vector<std::string> peers;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* opt) -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "eval-detect: %s needs a value\n", opt);
        std::exit(2);
      }
      return argv[++i];
    };
    NamedPath np;
    if (a == "--help" || a == "-h") {
      std::printf("%s", kUsage);
      return 0;
    } else if (a == "--data") {
      data = value("--data");
    } else if (a == "--model" || a == "--detections") {
      if (!split_named(value(a.c_str()), &np)) {
        std::fprintf(stderr, "eval-detect: %s expects NAME=PATH\n", a.c_str());
        return 2;
      }
      (a == "--model" ? models : lists).push_back(np);
    } else if (a == "--peers") {
      std::string list = value("--peers");
      if (list == "all") list = "haar,hog,dpm";
      for (std::size_t s = 0, e; s <= list.size(); s = e + 1) {
        e = list.find(',', s);
        if (e == std::string::npos) e = list.size();
        if (e > s) peers.push_back(list.substr(s, e - s));
      }
    } else if (a == "--haar") {
      haar_xml = value("--haar");
    } else if (a == "--dpm-model") {
      dpm_xml = value("--dpm-model");
    } else if (a == "--cache") {
      cache = value("--cache");
    } else if (a == "--plot") {
      plot_path = value("--plot");
    } else if (a == "--table") {
      table_path = value("--table");
    } else if (a == "--title") {
      title = value("--title");
    } else {
      std::fprintf(stderr, "eval-detect: unknown option %s\n%s", a.c_str(), kUsage);
      return 2;
    }
  }
  if (data.empty()) {
    std::fprintf(stderr, "%s", kUsage);
    return 2;
  }
  std::vector<AnnotatedImage> set;
  std::string error;
  if (!read_pascal_dataset(data, &set, &error)) {
    std::fprintf(stderr, "eval-detect: %s\n", error.c_str());
    return 1;
  }
  const auto truth = upper_body_truth(set);
  int gt = 0;
  for (const auto& t : truth) gt += static_cast<int>(t.size());
  std::fprintf(stderr, "%zu images, %d annotated people\n", set.size(), gt);

  std::vector<DetectorScore> scores;
  for (const auto& m : models) {
    std::vector<std::vector<ubd::Detection>> per_image;
    double ms = 0;
    if (!run_blob_over_set(m.path, set, &per_image, &ms, &error)) {
      std::fprintf(stderr, "eval-detect: %s: %s\n", m.name.c_str(), error.c_str());
      return 1;
    }
    DetectorScore s = m.kind == "full" || m.kind == "upper" ? score_mapped(m.name, per_image, m.kind == "full", truth)
                                                           : score_detector(m.name, per_image, truth);
    s.ms_per_image = ms;
    scores.push_back(s);
  }
  for (const auto& l : lists) {
    DetectionsByImage d;
    if (!read_detection_csv(l.path, &d, &error)) {
      std::fprintf(stderr, "eval-detect: %s\n", error.c_str());
      return 1;
    }
    if (l.kind == "full" || l.kind == "upper")
      scores.push_back(score_mapped(l.name, by_image(d, set), l.kind == "full", truth));
    else
      scores.push_back(score_detector(l.name, by_image(d, set), truth));
  }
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
    DetectionsByImage d;
    double ms = 0;
    if (!run_peer(*peer, set, cache, &d, &ms, &error)) {
      std::fprintf(stderr, "eval-detect: %s\n", error.c_str());
      return 1;
    }
    DetectorScore s = score_mapped(peer->name(), by_image(d, set), peer->full_body(), truth);
    s.ms_per_image = ms;
    scores.push_back(s);
  }
  const std::string table = score_table_markdown(scores);
  std::printf("%s", table.c_str());
  if (!table_path.empty()) std::ofstream(table_path) << table;
  if (!plot_path.empty() && !write_mr_fppi_plot(scores, title, plot_path, &error)) {
    std::fprintf(stderr, "eval-detect: %s\n", error.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

// Registered by hand rather than with UBD_COMMAND: the macro stringifies an identifier and the
// command name has a hyphen.
static const int kEvalDetectRegistered = ubd::cli::register_command(
    "eval-detect", "MR-FPPI evaluation (LAMR) of detector blobs and OpenCV peers", run_eval_detect);
