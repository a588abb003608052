#include "models/trainer/trainer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <random>

#include "engine/cli/progress.h"
#include "models/trainer/adaboost.h"
#include "models/trainer/cascade_calibration.h"
#include "models/trainer/detector_export.h"
#include "models/trainer/image_folder.h"
#include "models/trainer/parallel.h"
#include "models/trainer/positive_boxes.h"
#include "models/trainer/quantized_features.h"
#include "models/trainer/training_positives.h"
#include "models/trainer/training_windows.h"
#include "models/trainer/hard_negative_mining.h"
#include "platform/clock.h"

namespace ubd::train {
namespace {

bool check_config(const TrainerConfig& c, std::string* error) {
  const WindowGeometry& g = c.geometry;
  if (c.channels.channel_count() == 0) return *error = "no channels enabled", false;
  if (g.shrink != c.channels.shrink) return *error = "window shrink differs from the channel shrink", false;
  if (g.object_h <= 0 || g.object_w <= 0 || g.padded_h < g.object_h || g.padded_w < g.object_w ||
      g.padded_h % g.shrink || g.padded_w % g.shrink)
    return *error = "window: padded size must be >= object size and a multiple of shrink", false;
  if (g.square() && (g.padded_h - g.object_h) % (2 * g.shrink))
    return *error = "window: the square window's context must be a multiple of shrink per side", false;
  if (g.frame_pad_h < 0 || g.frame_pad_w < 0 || g.frame_pad_h % g.shrink || g.frame_pad_w % g.shrink)
    return *error = "window: frame padding must be a non-negative multiple of shrink", false;
  if (!(c.edge_cut_fraction >= 0.0 && c.edge_cut_fraction <= 1.0))
    return *error = "edge-cut fraction must be within [0, 1]", false;
  if (!(c.edge_cut_part_fraction >= 0.0 && c.edge_cut_part_fraction <= 1.0))
    return *error = "edge-cut part fraction must be within [0, 1]", false;
  if (c.edge_cut_part_fraction > 0.0 && !c.person_part_negatives)
    return *error = "edge-cut part negatives are cut copies of the person-part negatives, which are off", false;
  if (c.edge_cut_max_bottom < 0 || c.edge_cut_max_side < 0) return *error = "edge-cut cell caps must be >= 0", false;
  if (c.street_mask_margin < 0) return *error = "street mask margin must be >= 0", false;
  if (!c.street_negatives_dir.empty() && c.street_initial_negatives < 1)
    return *error = "street initial negatives must be >= 1", false;
  if (c.rounds.empty()) return *error = "no boosting rounds", false;
  for (std::size_t i = 0; i < c.rounds.size(); ++i)
    if (c.rounds[i] <= 0 || (i && c.rounds[i] < c.rounds[i - 1]))
      return *error = "rounds must be positive and non-decreasing tree counts", false;
  if (c.tree_depth < 1 || c.tree_depth > kMaxTreeDepth)
    return *error = "tree depth must be 1.." + std::to_string(kMaxTreeDepth), false;
  if (c.threads < 1) return *error = "threads must be >= 1", false;
  if (!c.part_box_csvs.empty() && !c.person_part_negatives && c.parts_per_crop == 0)
    return *error = "part-box crops give only person-part negatives, and both kinds are off", false;
  if ((c.near_miss_negatives || c.lower_part_negatives) && c.shape == WindowShape::kFullBody)
    return *error = "near-miss and lower-part negatives are upper-body squares: upperbody and halfbody shapes only",
           false;
  if ((c.near_miss_negatives || c.lower_part_negatives) && !c.person_part_negatives)
    return *error = "near-miss and lower-part negatives are person-part negatives, which are off", false;
  if (c.frame_cut_part_mining && c.shape == WindowShape::kFullBody)
    return *error = "frame-cut part mining cuts people below the waist: upperbody and halfbody shapes only", false;
  if (c.frame_cut_part_mining && c.parts_per_crop == 0)
    return *error = "frame-cut part mining needs person-part mining (parts per crop > 0)", false;
  if (!(c.frame_cut_part_max_iou > 0.0 && c.frame_cut_part_max_iou <= kPartMaxIou))
    return *error = "frame-cut part mining's IoU bound must be within (0, 0.5]", false;
  if (c.rotations_deg.empty()) return *error = "no positive rotations (0 alone keeps the crops as they are)", false;
  if (c.initial_negatives < 1) return *error = "initial negatives must be >= 1", false;
  if (!(c.max_positive_rejection >= 0.0 && c.max_positive_rejection < 1.0))
    return *error = "cascade reject must be within [0, 1)", false;
  if (!(c.cascade_keep > 0.0 && c.cascade_keep <= 1.0)) return *error = "cascade keep must be within (0, 1]", false;
  if (!(c.mining_margin >= 0.f) || !std::isfinite(c.mining_margin))
    return *error = "mining margin must be a finite number >= 0", false;
  if (c.negative_upscales.empty()) return *error = "no negative upscales (1 alone mines the images as they are)", false;
  for (double u : c.negative_upscales)
    if (!(u >= 1.0 && u <= 4.0)) return *error = "negative upscales must be within [1, 4]", false;
  return true;
}

bool list_limited(const std::string& dir, int limit, std::vector<std::string>* out, std::string* error) {
  if (!list_images(dir, out, error)) return false;
  if (limit > 0 && static_cast<int>(out->size()) > limit) out->resize(static_cast<std::size_t>(limit));
  return true;
}

// Keeps `keep` of the rows of a sample-major matrix, chosen by a seeded shuffle, in order.
void subsample_rows(std::vector<float>* x, std::size_t nf, std::size_t keep, std::uint64_t seed) {
  const std::size_t n = x->size() / nf;
  if (n <= keep) return;
  std::vector<std::size_t> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = i;
  std::mt19937_64 rng(seed);
  for (std::size_t i = n - 1; i > 0; --i) std::swap(idx[i], idx[rng() % (i + 1)]);  // Fisher-Yates, portable
  idx.resize(keep);
  std::sort(idx.begin(), idx.end());
  std::vector<float> out(keep * nf);
  for (std::size_t k = 0; k < keep; ++k) std::copy_n(x->data() + idx[k] * nf, nf, out.data() + k * nf);
  x->swap(out);
}

}  // namespace

bool train_detector(const TrainerConfig& cfg, DetectorModelData* out, TrainReport* report, std::string* error) {
  const double t_start = monotonic_ms();
  *report = TrainReport{};
  if (!check_config(cfg, error)) return false;

  // Images: positives (crops, then one entry per positive box), negatives, street frames, in one indexed list.
  TrainingPositives positives;
  if (!collect_training_positives(cfg, &positives, error)) return false;
  std::vector<std::string> neg;
  if (!list_limited(cfg.negatives_dir, cfg.max_negative_images, &neg, error)) return false;
  std::vector<std::string> street;
  StreetMasks masks;
  if (!cfg.street_negatives_dir.empty() &&
      !masks.load(cfg.street_negatives_dir, cfg.max_street_images, cfg.street_mask_margin, &street, error))
    return false;
  std::vector<PositiveBox> part_boxes;
  if (!read_positive_boxes(cfg.part_box_csvs, cfg.positive_box_root, 0, "--part-boxes", &part_boxes, error))
    return false;
  const std::vector<std::string>& pos = positives.crops;
  const std::vector<PositiveBox>& boxes = positives.boxes;
  const int first_box = static_cast<int>(pos.size());
  std::vector<std::string> images = positives.images;
  const int first_part_box = static_cast<int>(images.size());
  for (const PositiveBox& b : part_boxes) images.push_back(b.path);
  const int first_negative = static_cast<int>(images.size());
  images.insert(images.end(), neg.begin(), neg.end());
  const int first_street = static_cast<int>(images.size());
  images.insert(images.end(), street.begin(), street.end());
  report->positive_images = first_box;
  report->positive_boxes = static_cast<int>(boxes.size());
  report->part_box_images = static_cast<int>(part_boxes.size());
  report->negative_images = static_cast<int>(neg.size());
  report->street_images = static_cast<int>(street.size());

  std::vector<WindowJob> pos_jobs = std::move(positives.jobs), part_jobs, neg_jobs;
  // Each positive and part-box image's object box, for the person-part mining (rotation does
  // not move it).
  std::vector<Box> part_truth(static_cast<std::size_t>(first_negative));
  for (std::size_t i = 0; i < positives.uncut; ++i)
    part_truth[static_cast<std::size_t>(pos_jobs[i].image)] = pos_jobs[i].object;
  for (std::size_t i = 0; i < part_boxes.size(); ++i)
    part_truth[first_part_box + i] = object_box_of_person(cfg.shape, cfg.geometry, part_boxes[i].person);
  const std::vector<int> cut_rows = cfg.frame_cut_part_mining ? frame_cut_rows(part_truth, cfg.shape, cfg.seed)
                                                              : std::vector<int>();
  report->edge_cut_positives = static_cast<int>(pos_jobs.size() - positives.uncut);
  if (cfg.person_part_negatives) {
    const PartOptions parts{cfg.nested_part_negatives, cfg.near_miss_negatives, cfg.lower_part_negatives};
    person_part_jobs(pos, 0, cfg.shape, cfg.geometry, parts, &part_jobs);
    positive_box_part_jobs(boxes, first_box, cfg.shape, cfg.geometry, parts, &part_jobs);
    positive_box_part_jobs(part_boxes, first_part_box, cfg.shape, cfg.geometry, parts, &part_jobs);
    const std::size_t uncut_parts = part_jobs.size();
    add_edge_cut_copies(&part_jobs, cfg.edge_cut_part_fraction,
                        EdgeCutCells{cfg.edge_cut_max_bottom, cfg.edge_cut_max_side}, cfg.geometry, ~cfg.seed);
    report->edge_cut_parts = static_cast<int>(part_jobs.size() - uncut_parts);
  }
  if (!random_negative_jobs(neg, first_negative, cfg.initial_negatives, cfg.seed, cfg.geometry, &neg_jobs, error))
    return false;
  if (!street.empty()) {
    const std::size_t before = neg_jobs.size();
    const WindowFilter clear = [&](std::size_t i, const Box& b) { return masks.clear(i, b); };
    if (!random_negative_jobs(street, first_street, cfg.street_initial_negatives, cfg.seed + 0x57EE7, cfg.geometry,
                              &neg_jobs, error, clear))
      return false;
    report->street_negatives = static_cast<int>(neg_jobs.size() - before);
  }

  const FeatureSetup setup{cfg.channels, detector_pyramid(cfg.geometry), cfg.geometry};
  const std::size_t nf = static_cast<std::size_t>(window_feature_count(setup));
  report->features = static_cast<int>(nf);
  std::vector<float> xp, xparts, xn;
  if (!compute_window_features(images, pos_jobs, setup, cfg.threads, "positive windows", &xp, error)) return false;
  if (!compute_window_features(images, part_jobs, setup, cfg.threads, "person-part negatives", &xparts, error))
    return false;
  if (!compute_window_features(images, neg_jobs, setup, cfg.threads, "random negatives", &xn, error)) return false;
  report->positives = static_cast<int>(pos_jobs.size());
  report->part_negatives = static_cast<int>(part_jobs.size());
  report->random_negatives = static_cast<int>(neg_jobs.size());
  report->sample_seconds = (monotonic_ms() - t_start) / 1000.0;

  BoostedModel model;
  for (std::size_t r = 0; r < cfg.rounds.size(); ++r) {
    RoundReport rr;
    rr.trees = cfg.rounds[r];
    // Training matrix: positives, person parts, accumulated negatives.
    const std::size_t np = xp.size() / nf, nparts = xparts.size() / nf, nn = xn.size() / nf;
    std::vector<float> x;
    x.reserve((np + nparts + nn) * nf);
    x.insert(x.end(), xp.begin(), xp.end());
    x.insert(x.end(), xparts.begin(), xparts.end());
    x.insert(x.end(), xn.begin(), xn.end());
    std::vector<std::int8_t> y(np + nparts + nn, -1);
    std::fill(y.begin(), y.begin() + static_cast<std::ptrdiff_t>(np), 1);
    rr.negatives = static_cast<int>(nparts + nn);
    std::fprintf(stderr, "round %zu/%zu: %d trees on %zu positives, %zu negatives\n", r + 1, cfg.rounds.size(),
                 rr.trees, np, nparts + nn);
    const QuantizedFeatures q = quantize_features(x, static_cast<int>(y.size()), static_cast<int>(nf), cfg.threads);
    x.clear();
    x.shrink_to_fit();
    BoostOptions bo;
    bo.trees = rr.trees;
    bo.kind = cfg.boost;
    bo.tree_depth = cfg.tree_depth;
    bo.threads = cfg.threads;
    bo.progress_label = "  boosting";
    BoostStats stats;
    model = boost_trees(q, y, bo, &stats);
    rr.boost_seconds = stats.seconds;
    rr.first_error = stats.first_error;
    rr.last_error = stats.last_error;
    const CalibrationResult cal = calibrate_cascade(&model, xp, cfg.max_positive_rejection, cfg.threads);
    if (cfg.cascade_rule == CascadeRule::kTight) {
      const std::vector<float> base = model.stage_thresholds;
      tighten_stage_thresholds(ModelTraces(model, xp), base, cfg.cascade_keep, cfg.threads, &model.stage_thresholds);
    }
    report->lowest_stage_threshold = cal.lowest_threshold;
    report->relaxed_stages = cal.relaxed_stages;
    report->positive_rejection = cal.positive_rejection;

    if (r + 1 < cfg.rounds.size()) {
      const double t0 = monotonic_ms();
      std::vector<WindowJob> mined;
      if (!mine_negative_images(images, first_negative, static_cast<int>(neg.size()), model, cfg,
                                cfg.negatives_per_image, &mined, error))
        return false;
      if (!street.empty()) {
        const std::size_t before = mined.size();
        if (!mine_street_images(images, first_street, masks, model, cfg, cfg.negatives_per_image, &mined, error))
          return false;
        rr.mined_street = static_cast<int>(mined.size() - before);
      }
      rr.mined = static_cast<int>(mined.size());
      if (cfg.parts_per_crop > 0) {
        if (!mine_person_parts(images, 0, part_truth, model, cfg, cfg.parts_per_crop, &mined, error)) return false;
        rr.mined_parts = static_cast<int>(mined.size()) - rr.mined;
      }
      if (cfg.frame_cut_part_mining) {
        const std::size_t before = mined.size();
        if (!mine_person_parts(images, 0, part_truth, model, cfg, cfg.parts_per_crop, &mined, error,
                               cfg.frame_cut_part_max_iou, &cut_rows))
          return false;
        rr.mined_cut_parts = static_cast<int>(mined.size() - before);
      }
      if (!compute_window_features(images, mined, setup, cfg.threads, "  mined windows", &xn, error)) return false;
      subsample_rows(&xn, nf, static_cast<std::size_t>(cfg.max_negatives), cfg.seed + r + 1);
      rr.mine_seconds = (monotonic_ms() - t0) / 1000.0;
      std::fprintf(stderr,
                   "  mined %d false positives (%d in street frames), %d person parts, %d on frame-cut crops (%zu "
                   "negatives kept)\n",
                   rr.mined, rr.mined_street, rr.mined_parts, rr.mined_cut_parts, xn.size() / nf);
    }
    report->rounds.push_back(rr);
  }

  std::size_t kept = 0;
  const std::size_t np = xp.size() / nf;
  for (std::size_t i = 0; i < np; ++i) {
    bool rejected = false;
    model.score(xp.data() + i * nf, &rejected);
    kept += !rejected;
  }
  report->training_positive_recall = np ? static_cast<double>(kept) / np : 0.0;
  *out = export_detector(model, cfg.channels, cfg.geometry);
  report->total_seconds = (monotonic_ms() - t_start) / 1000.0;
  return true;
}

}  // namespace ubd::train
