#include "models/eval/peer_runner.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "engine/cli/progress.h"
#include "platform/clock.h"

namespace ubd::eval {
namespace {
namespace fs = std::filesystem;

std::string slug(const std::string& s) {
  std::string o;
  for (char c : s) o += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(c)) : '_';
  return o;
}

}  // namespace

std::string peer_cache_stem(const std::string& cache, const std::string& peer_name, const std::string& set_root,
                            View view) {
  if (cache.empty()) return "";
  fs::path root = fs::path(set_root).lexically_normal();
  if (root.filename().empty()) root = root.parent_path();  // "data/pennfudan/" names pennfudan too
  return cache + "/" + slug(peer_name) + "_" + slug(root.filename().string()) + "_" + view_name(view);
}

bool run_peer_over_set(PeerDetector& peer, const std::vector<AnnotatedImage>& set, const std::string& set_root,
                       View view, const std::string& cache, DetectionsByImage* dets, double* ms_per_image,
                       std::string* error) {
  const std::string stem = peer_cache_stem(cache, peer.name(), set_root, view);
  const std::string csv = stem + ".csv", ms_file = stem + ".ms";
  if (!stem.empty() && fs::exists(csv) && fs::exists(ms_file)) {
    std::ifstream(ms_file) >> *ms_per_image;
    std::fprintf(stderr, "%s (%s view): cached detections %s\n", peer.name().c_str(), view_name(view), csv.c_str());
    return read_detection_csv(csv, dets, error);
  }
  dets->clear();
  Progress progress(peer.name() + " (" + view_name(view) + " view)", set.size());
  double total_ms = 0;
  for (const auto& img : set) {
    const cv::Mat bgr = cv::imread(img.image_path, cv::IMREAD_COLOR);
    if (bgr.empty()) {
      *error = "cannot read image " + img.image_path;
      return false;
    }
    const cv::Mat seen = view_image(bgr, view, robot_cut_row(img.persons));
    const double t0 = monotonic_ms();
    (*dets)[fs::path(img.image_path).filename().string()] = peer.detect(seen);
    total_ms += monotonic_ms() - t0;
    progress.tick();
  }
  progress.done();
  *ms_per_image = set.empty() ? 0 : total_ms / static_cast<double>(set.size());
  if (!stem.empty()) {
    fs::create_directories(cache);
    if (!write_detection_csv(csv, *dets, error)) return false;
    std::ofstream(ms_file) << *ms_per_image << "\n";
  }
  return true;
}

}  // namespace ubd::eval
