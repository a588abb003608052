// Everything a training run depends on. The same config and seed give the same blob.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/channels/channel_config.h"
#include "engine/channels/pyramid.h"
#include "models/trainer/adaboost.h"
#include "models/trainer/cascade_calibration.h"
#include "models/trainer/window_geometry.h"

namespace ubd::train {

struct TrainerConfig {
  // Data.
  std::string positives_dir;        // INRIA-style crops (person 96 px tall, training_windows.h); "" with boxes
  std::string extra_positives_dir;  // optional second folder of the same kind (e.g. MIT)
  std::string negatives_dir;        // person-free images
  // Crops with an explicit person box (positive_boxes.h): CSVs of file,x,y,w,h, relative file
  // names taken from positive_box_root; only the first max_positive_boxes lines (0 = all).
  std::vector<std::string> positive_box_csvs;
  std::string positive_box_root;
  int max_positive_boxes = 0;
  // Crops with a person box (same CSV format and root) used only for person-part negatives,
  // never as positives: large people, whose parts the runtime sees sharp at downscaled levels
  // where the INRIA crops' parts can only be cut from upscaled (blurred) images.
  std::vector<std::string> part_box_csvs;
  // Street frames with person masks (CamVid layout: DIR/frames/<stem>.jpg|png and
  // DIR/person_masks/<stem>.png, white = person): random windows and mined false positives
  // only where the padded window is clear of the mask dilated by street_mask_margin pixels.
  std::string street_negatives_dir;
  int street_mask_margin = 8;
  int street_initial_negatives = 5000;  // random street windows before the first round
  int max_street_images = 0;            // 0 = all
  int max_positive_images = 0;          // 0 = all (small values make tiny test configs)
  int max_negative_images = 0;

  // Model.
  ChannelConfig channels;
  WindowShape shape = WindowShape::kUpperBody;     // where the object lies in the positive crops
  WindowGeometry geometry;                         // window_geometry(shape) unless changed
  std::vector<int> rounds = {32, 128, 512, 2048};  // trees per bootstrapping round; the last is the model
  BoostKind boost = BoostKind::kDiscrete;
  int tree_depth = 2;  // levels of every tree, 1..kMaxTreeDepth (the paper: 2)

  // Samples.
  std::vector<double> rotations_deg = {-3.0, 0.0, 3.0};
  bool mirror = true;
  bool person_part_negatives = true;  // torso and legs windows of the positive crops
  bool nested_part_negatives = true;  // and six nested/shifted squares per crop (training_windows.h)
  // Near-miss squares (IoU 0.3-0.5 with the upper body: larger, and shifted up or down by
  // 0.4 side) added to the person-part negatives; upper-body shape only.
  bool near_miss_negatives = false;
  // Six smaller squares lower on the body (chest and belly) added to the person-part
  // negatives (training_windows.h); upper- and half-body shapes.
  bool lower_part_negatives = false;
  // This fraction of the person-part negatives gets an edge-cut copy too, cut as the positives'
  // copies are (edge_cut_max_*): a person's part whose window the frame cuts, so that the border
  // padding itself does not read as evidence of a person. 0 = none.
  double edge_cut_part_fraction = 0.0;
  // Edge-cut positives: this fraction of the positive windows gets one more copy whose bottom
  // (2/3 of the copies) or one side (1/3) is replaced by the pyramid's border padding, as if
  // the frame ended there (training_windows.h has the cut distribution). 0 = none.
  double edge_cut_fraction = 0.0;
  int edge_cut_max_bottom = 0, edge_cut_max_side = 0;  // cells; 0 = the frame padding's (3)
  int initial_negatives = 10000;                       // random windows before the first round
  int negatives_per_image = 25;  // bootstrapping: at most this many false positives per image and round
  int max_negatives = 25000;     // accumulated negatives kept (older ones subsampled)
  int parts_per_crop = 3;        // bootstrapping: person-part mistakes per positive crop and round
  // Person-part mining also on a copy of each positive and part-box crop cut by the frame's
  // bottom below the person's waist (training_windows.h, frame_cut_rows), parts_per_crop more
  // per crop and round: the runtime's mistakes on a person the frame cuts (hips, hands, bags
  // and torso read with the border padding below them), cut where the runtime sees them cut.
  // Unlike edge-cut copies of fixed part squares (edge_cut_part_fraction), the cut is never
  // above the waist, so a cut part never has the padding where a cut positive has its waist.
  // Upper and half body.
  bool frame_cut_part_mining = false;
  // On the frame-cut crops only windows overlapping the crop's object box by IoU below this are
  // mined (the whole crops' bound is PASCAL's 0.5, kPartMaxIou): lower keeps near misses of a
  // cut person, which share most of its window, out of the negatives.
  double frame_cut_part_max_iou = 0.5;
  // Bootstrapping scans with every stage threshold lowered by this much, so that windows the
  // cascade narrowly rejects are mined too (the person-free images run out of false
  // positives that pass the full cascade after a few rounds). 0 = the model as exported.
  float mining_margin = 0.f;
  // Hard negatives are also mined on these upscaled copies of the person-free images and, with
  // mirror_negative_images, on their mirror images: more distinct windows from the same images
  // once the originals run out of false positives. {1} and false mine as the toolbox does.
  std::vector<double> negative_upscales = {1.0};
  bool mirror_negative_images = false;
  int min_positives = 100;  // refuse to train on fewer (after augmentation)

  // Calibration: per-stage thresholds that reject at most this fraction of the training
  // positives (cascade_calibration.h).
  double max_positive_rejection = 0.01;
  // kTight then raises every stage to the kept positives' lowest running score
  // (cascade_calibration.h): cascade_keep of the positives the calibrated cascade passes.
  CascadeRule cascade_rule = CascadeRule::kToolbox;
  double cascade_keep = 1.0;

  std::uint64_t seed = 1;
  int threads = 2;
};

// Pyramid settings of the exported detector for a geometry: 8 scales per octave, 7
// approximated, the toolbox's lambdas, context padding equal to the window's context and
// the smallest level the object size.
PyramidConfig detector_pyramid(const WindowGeometry& g);

// Channel sets of the paper's four variants: a = GM+HOG, b = LUV+GM+HOG, c = LUV+GM+HOG+LBP,
// d = GM+HOG+LBP. False for an unknown letter.
bool variant_channels(char variant, ChannelConfig* out);

}  // namespace ubd::train
