// Bootstrapping: the current model's mistakes, found by the engine's own Detector on the
// exported blob (so training sees exactly what the runtime reports, NMS included).
//  - false positives on the person-free images: the best `per_image` of each image, pooled
//    over its scans at TrainerConfig::negative_upscales and, if mirror_negative_images, over
//    their mirror images (a mirrored window is cut from the original and flipped);
//  - person-part mistakes on the positive crops, each also scanned upscaled 2x and 3x so
//    that heads, necks, torsos and legs appear at the object size: detections whose IoU with
//    the crop's object box (upper-body square or full-body box) is below kPartMaxIou are
//    wrong in position or scale (PASCAL counts them as false positives), the best
//    `per_image` of each crop are kept. Person-free negatives never contain these, and on
//    street images they are the strongest false alarms. Optionally also on a copy of each
//    crop cut by the frame below the waist (TrainerConfig::frame_cut_part_mining);
//  - with street frames: false positives whose padded window is clear of the frame's
//    dilated person mask (street_negatives.h).
// The scan uses the model's stage thresholds lowered by TrainerConfig::mining_margin.
// Mined windows are re-cut from the image and their features computed exactly, like the
// positives' (the toolbox does the same). Taking them from the Detector's pyramid instead
// (approximated levels included) was measured worse: 75% vs 63% LAMR for variant b on
// Penn-Fudan dev, the model learning "approximated" vs "exact" rather than person vs not.
// The runtime's channel padding at frame borders is reproduced on the crops instead
// (window_jobs.h).
#pragma once

#include <string>
#include <vector>

#include "models/trainer/boosted_trees.h"
#include "models/trainer/street_negatives.h"
#include "models/trainer/trainer_config.h"
#include "models/trainer/window_jobs.h"

namespace ubd::train {

constexpr double kPartMaxIou = 0.5;  // PASCAL's match threshold: below it, a false positive

// images[first, first + count) are scanned; jobs refer to indices in `images`.
bool mine_negative_images(const std::vector<std::string>& images, int first, int count, const BoostedModel& model,
                          const TrainerConfig& cfg, int per_image, std::vector<WindowJob>* jobs, std::string* error);
// Street frames images[first, first + masks.size()): false positives whose padded window is
// clear of the frame's dilated person mask.
bool mine_street_images(const std::vector<std::string>& images, int first, const StreetMasks& masks,
                        const BoostedModel& model, const TrainerConfig& cfg, int per_image,
                        std::vector<WindowJob>* jobs, std::string* error);
// truth[i]: the object box of images[first + i] (the positive crop's upper-body square or full-body box).
// Windows overlapping it by IoU >= max_iou are not mistakes. frame_rows (optional, like truth):
// scan each image cut by a frame's bottom at that row (training_windows.h, frame_cut_rows); the
// mined windows carry the cut (WindowJob::frame_rows).
bool mine_person_parts(const std::vector<std::string>& images, int first, const std::vector<Box>& truth,
                       const BoostedModel& model, const TrainerConfig& cfg, int per_image, std::vector<WindowJob>* jobs,
                       std::string* error, double max_iou = kPartMaxIou, const std::vector<int>* frame_rows = nullptr);

}  // namespace ubd::train
