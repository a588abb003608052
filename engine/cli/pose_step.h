// `ubd detect`'s pose step: classifies every detection's upper body (pose_square() of
// engine/core/upper_body.h), adds "pose": {"label": .., "scores": {..}} to its JSON and its
// class to its label, and draws the orientation as an arrow seen from above: S (chest to the
// camera) points down, N up, E right, W left.
#pragma once

#include <memory>
#include <string>

#include "engine/cli/detection_annotation.h"

namespace ubd::cli {

// The pose step with the model at `path` ("" = the shipped default); nullptr with *error when
// the model cannot be used.
std::unique_ptr<DetectionAnnotator> make_pose_annotator(const std::string& path, std::string* error);

}  // namespace ubd::cli
