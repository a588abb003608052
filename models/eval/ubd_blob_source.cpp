#include "models/eval/ubd_blob_source.h"

#include <algorithm>

#include <opencv2/imgcodecs.hpp>

#include "engine/detect/detector.h"
#include "engine/cli/progress.h"
#include "platform/clock.h"
#include "platform/file_map.h"

namespace ubd::eval {
namespace {
constexpr int kSizeHeadroom = 8;
constexpr int kEvalMaxCandidates = 1 << 18;
}  // namespace

bool run_blob_over_set(const std::string& blob_path, const std::vector<AnnotatedImage>& set, View view,
                       std::vector<std::vector<Detection>>* per_image, double* ms_per_image, std::string* error) {
  MappedFile file;
  if (!file.open(blob_path.c_str())) {
    *error = "cannot map " + blob_path + ": " + file.error();
    return false;
  }
  DetectorModel model;
  if (model.open(file.data(), file.size()) != Status::kOk) {
    *error = blob_path + ": " + model.error();
    return false;
  }
  // Decoded up front: the detector is sized for the largest image, and annotation files do
  // not always state the true size (Penn-Fudan has a few that do not).
  std::vector<cv::Mat> images(set.size());
  int max_w = 1, max_h = 1;
  for (std::size_t i = 0; i < set.size(); ++i) {
    images[i] = cv::imread(set[i].image_path, cv::IMREAD_COLOR);
    if (images[i].empty()) {
      *error = "cannot read image " + set[i].image_path;
      return false;
    }
    images[i] = view_image(images[i], view, robot_cut_row(set[i].persons));
    max_w = std::max(max_w, images[i].cols), max_h = std::max(max_h, images[i].rows);
  }
  // Headroom: the pyramid rounds level sizes to multiples of shrink and can round a frame of
  // exactly the maximum size up past it (906 px wide -> 908), which it then refuses.
  max_w += kSizeHeadroom, max_h += kSizeHeadroom;
  // The MR-FPPI curve wants every window that passes the cascade on large images with large
  // people, more than the runtime's default candidate budget.
  DetectorLimits limits;
  limits.max_candidates = kEvalMaxCandidates;
  std::vector<std::uint8_t> arena(Detector::arena_bytes(model, max_w, max_h, limits));
  Detector det;
  Status s = det.init(model, max_w, max_h, arena.data(), arena.size(), limits);
  if (s != Status::kOk) {
    *error = std::string("detector init: ") + status_message(s);
    return false;
  }
  per_image->assign(set.size(), {});
  double total_ms = 0;
  Progress progress(blob_path + " (" + view_name(view) + " view)", set.size());
  for (std::size_t i = 0; i < set.size(); ++i) {
    const cv::Mat& bgr = images[i];
    const ImageView view{bgr.data, bgr.cols, bgr.rows, static_cast<std::ptrdiff_t>(bgr.step[0]), PixelFormat::kBgr8};
    Detections found;
    const double t0 = monotonic_ms();
    s = det.detect(view, &found);
    total_ms += monotonic_ms() - t0;
    if (s != Status::kOk && s != Status::kFrameTooSmall) {
      *error = set[i].image_path + ": detect failed: " + status_message(s);
      return false;
    }
    if (s == Status::kOk) (*per_image)[i].assign(found.items, found.items + found.count);
    progress.tick();
  }
  progress.done();
  *ms_per_image = set.empty() ? 0 : total_ms / static_cast<double>(set.size());
  return true;
}

}  // namespace ubd::eval
