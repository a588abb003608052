// The detector trainer (the toolbox's acfTrain, in C++): positives and random negatives,
// then one boosting run per round, each followed by mining the current model's false
// positives on the negative images (and street frames, clear of their person masks)
// (bootstrapping); the last round's model is calibrated and exported as detector blob data.
// The window is the upper-body square or the full-body box (window_geometry.h, which also
// gives the full-body box's mapping to the upper-body square).
//
// USAGE
//   TrainerConfig cfg; cfg.positives_dir = ...; cfg.negatives_dir = ...; variant_channels('d', &cfg.channels);
//   DetectorModelData model; TrainReport report; std::string err;
//   if (!train_detector(cfg, &model, &report, &err)) fprintf(stderr, "%s\n", err.c_str());
//   std::vector<uint8_t> blob = build_detector_blob(model, &err);
#pragma once

#include <string>
#include <vector>

#include "models/format/detector_blob.h"
#include "models/trainer/trainer_config.h"

namespace ubd::train {

struct RoundReport {
  int trees = 0;
  int negatives = 0;        // negatives the round trained on
  int mined = 0;            // false positives added after it (0 for the last round)
  int mined_street = 0;     // of which in street frames
  int mined_parts = 0;      // person-part mistakes added after it
  int mined_cut_parts = 0;  // and on the frame-cut crops (TrainerConfig::frame_cut_part_mining)
  double boost_seconds = 0, mine_seconds = 0;
  double first_error = 0, last_error = 0;
};

struct TrainReport {
  int positive_images = 0;  // crops of the INRIA convention (positives_dir, extra_positives_dir)
  int positive_boxes = 0;   // crops with a person box (positive_box_csvs)
  int part_box_images = 0;  // crops giving only person-part negatives (part_box_csvs)
  int positives = 0, part_negatives = 0, random_negatives = 0, negative_images = 0;
  int edge_cut_positives = 0;                   // of the positives
  int edge_cut_parts = 0;                       // of the person-part negatives
  int street_images = 0, street_negatives = 0;  // street_negatives: of the random negatives
  int features = 0;
  float lowest_stage_threshold = -1;  // calibration: most lenient stage threshold
  int relaxed_stages = 0;             // stages calibrated below -1
  double positive_rejection = 0;
  double training_positive_recall = 0;  // training positives scoring above the cascade
  double sample_seconds = 0, total_seconds = 0;
  std::vector<RoundReport> rounds;
};

bool train_detector(const TrainerConfig& config, DetectorModelData* model, TrainReport* report, std::string* error);

}  // namespace ubd::train
