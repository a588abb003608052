// Bootstrapping: the current model's mistakes, found by the engine's own Detector on the
// exported blob (so training sees exactly what the runtime reports, NMS included), and
// described by the features of the Detector's own pyramid level at that window (not by
// re-cutting a crop): windows that overlap the frame border see the runtime's channel
// padding, which a crop with replicated pixels does not reproduce (LBP is padded with 0, a
// value no image region produces), so such windows must be learnt from runtime features.
//  - false positives on the person-free images: the best `per_image` of each image;
//  - person-part mistakes on the positive crops, each also scanned upscaled 2x and 3x so
//    that heads, necks, torsos and legs appear at the object size: detections whose IoU with
//    the crop's upper-body square is at most kPartMaxIou (0.5) are wrong in position or scale (PASCAL
//    counts them as false positives), the best `per_image` of each crop are kept. Person-free
//    negatives never contain these, and on street images they are the strongest false alarms:
//    on Penn-Fudan the commonest miss was a window 0.5-0.7x the truth, nested in it over the
//    chest (IoU 0.4-0.49), outscoring and suppressing the right window.
#pragma once

#include <string>
#include <vector>

#include "models/trainer/boosted_trees.h"
#include "models/trainer/trainer_config.h"

namespace ubd::train {

constexpr double kPartMaxIou = 0.5;

// images[first, first + count) are scanned; the mined windows' feature rows (layout of
// window_features.h) are appended to *features, image by image; returns how many in *mined.
bool mine_negative_images(const std::vector<std::string>& images, int first, int count, const BoostedModel& model,
                          const TrainerConfig& cfg, int per_image, std::vector<float>* features, int* mined,
                          std::string* error);
bool mine_person_parts(const std::vector<std::string>& images, int first, int count, const BoostedModel& model,
                       const TrainerConfig& cfg, int per_image, std::vector<float>* features, int* mined,
                       std::string* error);

}  // namespace ubd::train
