#include "models/eval/ubd_blob_source.h"

#include <opencv2/imgcodecs.hpp>

#include "engine/cli/progress.h"
#include "models/eval/detector_runner.h"

namespace ubd::eval {
namespace {
// The MR-FPPI curve wants every window that passes the cascade on large images with large
// people, more than the runtime's default candidate budget.
constexpr int kEvalMaxCandidates = 1 << 18;
}  // namespace

bool run_blob_over_set(const std::string& blob_path, const std::vector<AnnotatedImage>& set, View view,
                       std::vector<std::vector<Detection>>* per_image, double* ms_per_image, std::string* error) {
  DetectorRunner runner;
  if (!runner.open_file(blob_path, error)) return false;
  // Decoded up front: the detector is sized for the largest image, and annotation files do
  // not always state the true size (Penn-Fudan has a few that do not).
  std::vector<cv::Mat> images(set.size());
  for (std::size_t i = 0; i < set.size(); ++i) {
    images[i] = cv::imread(set[i].image_path, cv::IMREAD_COLOR);
    if (images[i].empty()) {
      *error = "cannot read image " + set[i].image_path;
      return false;
    }
    images[i] = view_image(images[i], view, robot_cut_row(set[i].persons));
  }
  DetectorLimits limits;
  limits.max_candidates = kEvalMaxCandidates;
  if (!runner.init_for(images, limits, error)) return false;
  per_image->assign(set.size(), {});
  double total_ms = 0;
  Progress progress(blob_path + " (" + view_name(view) + " view)", set.size());
  for (std::size_t i = 0; i < set.size(); ++i) {
    double ms = 0;
    if (!runner.detect(images[i], DetectOptions(), &(*per_image)[i], error, &ms)) {
      *error = set[i].image_path + ": " + *error;
      return false;
    }
    total_ms += ms;
    progress.tick();
  }
  progress.done();
  *ms_per_image = set.empty() ? 0 : total_ms / static_cast<double>(set.size());
  return true;
}

}  // namespace ubd::eval
