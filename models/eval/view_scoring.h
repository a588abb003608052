// Scores one detector in each asked view (robot_view.h): per-view detections from its source,
// the box mapping fitted once, ignore regions of the view, one DetectorScore per view.
//
// A peer's box mapping is a property of the detector, not of the view: it is fitted on the full
// view (run for that even when only the robot view is asked for) and applied unchanged to the
// robot view, so the robot view measures what the cut does to the detector rather than a refit
// to cut people. A source with no full view is fitted on its robot view (the table says so).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/core/box.h"
#include "models/eval/annotation.h"
#include "models/eval/evaluation.h"
#include "models/eval/ignore_regions.h"
#include "models/eval/robot_view.h"

namespace ubd::eval {

using PerImage = std::vector<std::vector<Detection>>;

enum class BoxKind {
  kSquare,      // upper-body squares already (ubd's blobs): scored as they come
  kPedestrian,  // whole-person boxes: mapped, fit started from the DESIGN.md section 6 square
  kUpperBody,   // another detector's upper-body boxes: mapped, fit started from the identity
};

struct DetectorSource {
  std::string name;
  BoxKind boxes = BoxKind::kSquare;
  std::vector<View> views;  // the views it can produce
  // Detections per image of the set in `view` (view coordinates = full-image coordinates).
  std::function<bool(View view, PerImage* out, double* ms_per_image, std::string* error)> run;
  bool has(View v) const;
};

// Regions per image of `set` as seen in `view`: in the robot view cut at the image's cut row.
std::vector<std::vector<Box>> ignore_regions_in_view(const IgnoreRegionsByImage& regions,
                                                     const std::vector<AnnotatedImage>& set, View view);

// Appends one score per view of `views` the source has; ignore_by_view[i] belongs to views[i].
// `iou`: the matching threshold of score_detector() (the mapping fit keeps PASCAL's).
bool score_in_views(const DetectorSource& source, const std::vector<View>& views,
                    const std::vector<std::vector<Box>>& truth,
                    const std::vector<std::vector<std::vector<Box>>>& ignore_by_view,
                    std::vector<DetectorScore>* scores, std::string* error, double iou = kPascalIou);

}  // namespace ubd::eval
