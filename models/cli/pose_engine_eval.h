// Scores a pose blob through the engine (PoseModel + PoseClassifier) on samples cut from their
// original images: the shipped model's own accuracy, as the robot would get it.
#pragma once

#include <string>
#include <vector>

#include "models/pose/pose_detected.h"
#include "models/pose/pose_samples.h"

namespace ubd::cli {

struct EngineEval {
  std::vector<int> truth, predicted;
  double ms_per_person = 0;
  std::size_t blob_bytes = 0;
  std::string solver;  // PoseModel::solver_name()
};

bool engine_eval(const std::string& blob_path, const std::vector<pose::PoseSample>& samples, EngineEval* out,
                 std::string* error);

// The same on the detector's boxes matched to `people` (pose::detect_and_match: IoU > 0.5);
// `offsets`: the matched boxes against the annotated squares.
bool engine_eval_on_detections(const std::string& blob_path, const std::string& detector_blob,
                               const std::vector<pose::PoseSample>& people, float det_min_score, EngineEval* out,
                               pose::BoxOffsets* offsets, std::string* error);

}  // namespace ubd::cli
