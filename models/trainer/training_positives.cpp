#include "models/trainer/training_positives.h"

#include "models/trainer/image_folder.h"
#include "models/trainer/training_windows.h"

namespace ubd::train {
namespace {

bool list_limited(const std::string& dir, int limit, std::vector<std::string>* out, std::string* error) {
  if (!list_images(dir, out, error)) return false;
  if (limit > 0 && static_cast<int>(out->size()) > limit) out->resize(static_cast<std::size_t>(limit));
  return true;
}

}  // namespace

bool collect_training_positives(const TrainerConfig& cfg, TrainingPositives* out, std::string* error) {
  *out = TrainingPositives{};
  if (cfg.positives_dir.empty() && cfg.positive_box_csvs.empty())
    return *error = "no positives: give a crop folder or positive-box CSVs", false;
  std::vector<std::string> extra;
  if (!cfg.positives_dir.empty() && !list_limited(cfg.positives_dir, cfg.max_positive_images, &out->crops, error))
    return false;
  if (!cfg.extra_positives_dir.empty() &&
      !list_limited(cfg.extra_positives_dir, cfg.max_positive_images, &extra, error))
    return false;
  out->crops.insert(out->crops.end(), extra.begin(), extra.end());
  if (!read_positive_boxes(cfg.positive_box_csvs, cfg.positive_box_root, cfg.max_positive_boxes, "--pos-boxes",
                           &out->boxes, error))
    return false;
  const int first_box = static_cast<int>(out->crops.size());
  out->images = out->crops;
  for (const PositiveBox& b : out->boxes) out->images.push_back(b.path);

  if (!positive_jobs(out->crops, 0, cfg.rotations_deg, cfg.mirror, cfg.shape, cfg.geometry, &out->jobs, error))
    return false;
  positive_box_jobs(out->boxes, first_box, cfg.rotations_deg, cfg.mirror, cfg.shape, cfg.geometry, &out->jobs);
  if (static_cast<int>(out->jobs.size()) < cfg.min_positives) {
    *error = "too few positives: " + std::to_string(out->jobs.size()) + " windows from " +
             std::to_string(out->images.size()) + " images, at least " + std::to_string(cfg.min_positives) + " needed";
    return false;
  }
  out->uncut = out->jobs.size();
  add_edge_cut_copies(&out->jobs, cfg.edge_cut_fraction, EdgeCutCells{cfg.edge_cut_max_bottom, cfg.edge_cut_max_side},
                      cfg.geometry, cfg.seed);
  return true;
}

}  // namespace ubd::train
