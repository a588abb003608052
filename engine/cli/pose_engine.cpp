#include "engine/cli/pose_engine.h"

#include <cstdio>
#include <new>

#include "engine/cli/model_locator.h"

namespace ubd::cli {

std::string default_pose_model() {
  const std::string dir = executable_dir();
  return (dir.empty() ? std::string(".") : dir) + "/models/pose.ubm";
}

bool PoseEngine::load(const std::string& path, std::string* error) {
  if (!blob.open(path.c_str())) {
    *error = "cannot open pose model " + path + ": " + blob.error();
    return false;
  }
  if (model.open(blob.data(), blob.size()) != Status::kOk) {
    *error = path + ": " + model.error();
    return false;
  }
  const std::size_t bytes = PoseClassifier::arena_bytes(model);
  try {
    arena_buf.assign(bytes, 0);
  } catch (const std::bad_alloc&) {
    *error = "out of memory: the pose classifier needs " + std::to_string(bytes >> 20) + " MB";
    return false;
  }
  arena = Arena(arena_buf.data(), arena_buf.size());
  const Status s = classifier.init(model, arena);
  if (s != Status::kOk) {
    *error = std::string("pose classifier: ") + status_message(s);
    return false;
  }
  return true;
}

std::string pose_scores_json(const PoseResult& r) {
  std::string out = "{";
  for (int k = 0; k < kPoseClassCount; ++k) {
    char b[48];
    std::snprintf(b, sizeof b, "%s\"%s\": %.4f", k ? ", " : "", pose_class_name(k), r.scores[k]);
    out += b;
  }
  return out + "}";
}

}  // namespace ubd::cli
