// The trainer's positive windows, in one place, so that a tool that re-calibrates an existing
// blob (ubd-offline tighten-cascade) sees exactly the windows the trainer calibrated on: the
// crops of the two folders, the crops with a person box, every rotation and mirror, and the
// seeded edge-cut copies.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "models/trainer/positive_boxes.h"
#include "models/trainer/trainer_config.h"
#include "models/trainer/window_jobs.h"

namespace ubd::train {

struct TrainingPositives {
  std::vector<std::string> crops;   // positives_dir then extra_positives_dir: images [0, crops.size())
  std::vector<PositiveBox> boxes;   // box i is image crops.size() + i
  std::vector<std::string> images;  // crops, then one entry per box
  std::vector<WindowJob> jobs;      // the uncut windows first, then the edge-cut copies
  std::size_t uncut = 0;
};

// Lists and checks the positives of `cfg` (refusing too few windows, cfg.min_positives, counted
// before the edge-cut copies) and builds their jobs. Features: compute_window_features(images, jobs).
bool collect_training_positives(const TrainerConfig& cfg, TrainingPositives* out, std::string* error);

}  // namespace ubd::train
