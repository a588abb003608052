#include "models/cli/pose_engine_eval.h"

#include <opencv2/imgcodecs.hpp>

#include "engine/cli/input_file.h"
#include "engine/pose/pose_classifier.h"
#include "platform/arena.h"
#include "platform/clock.h"

namespace ubd::cli {

bool engine_eval(const std::string& blob_path, const std::vector<pose::PoseSample>& samples, EngineEval* out,
                 std::string* error) {
  std::vector<std::uint8_t> blob;
  if (!read_whole_file(blob_path, &blob, error)) return false;
  PoseModel model;
  if (model.open(blob.data(), blob.size()) != Status::kOk) {
    *error = blob_path + ": the engine rejects the blob: " + model.error();
    return false;
  }
  std::vector<std::uint8_t> arena_buf(PoseClassifier::arena_bytes(model));
  Arena arena(arena_buf.data(), arena_buf.size());
  PoseClassifier classifier;
  if (classifier.init(model, arena) != Status::kOk) {
    *error = "pose classifier init failed";
    return false;
  }
  *out = EngineEval{};
  out->blob_bytes = blob.size();
  out->solver = model.solver_name();
  double ms = 0;
  std::string last_path;
  cv::Mat img;
  for (const pose::PoseSample& s : samples) {
    if (s.image != last_path) {
      img = cv::imread(s.image, cv::IMREAD_COLOR);
      last_path = s.image;
    }
    if (img.empty()) {
      *error = "cannot decode " + s.image;
      return false;
    }
    const ImageView view{img.data, img.cols, img.rows, static_cast<std::ptrdiff_t>(img.step[0]), PixelFormat::kBgr8};
    PoseResult r;
    const double t0 = monotonic_ms();
    const Status st = classifier.classify(view, s.box, &r);
    ms += monotonic_ms() - t0;
    if (st != Status::kOk) {
      *error = s.image + ": " + status_message(st);
      return false;
    }
    out->truth.push_back(s.label);
    out->predicted.push_back(static_cast<int>(r.label));
  }
  out->ms_per_person = samples.empty() ? 0 : ms / samples.size();
  return true;
}

bool engine_eval_on_detections(const std::string& blob_path, const std::string& detector_blob,
                               const std::vector<pose::PoseSample>& people, float det_min_score, EngineEval* out,
                               pose::BoxOffsets* offsets, std::string* error) {
  std::vector<pose::PoseSample> found;
  return pose::detect_and_match(detector_blob, people, det_min_score, &found, offsets, error) &&
         engine_eval(blob_path, found, out, error);
}

}  // namespace ubd::cli
