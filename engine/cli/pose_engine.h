// The pose classifier as the runtime command uses it: the model file mapped, the classifier
// initialised over its own arena, and its scores as JSON. `ubd classify` and `ubd detect`'s pose
// step (pose_step.h) each load one per run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/pose/pose_classifier.h"
#include "platform/arena.h"
#include "platform/file_map.h"

namespace ubd::cli {

// <exe dir>/models/pose.ubm (the build copies models/shipped/ there, like the detector's blob).
std::string default_pose_model();

struct PoseEngine {
  MappedFile blob;
  PoseModel model;
  std::vector<std::uint8_t> arena_buf;
  Arena arena;
  PoseClassifier classifier;

  // False with *error (one line) when the file, the model or the arena cannot be had.
  bool load(const std::string& path, std::string* error);
};

// {"N": 0.1234, "NE": ..., ...}: one score per class, in class order.
std::string pose_scores_json(const PoseResult& result);

}  // namespace ubd::cli
