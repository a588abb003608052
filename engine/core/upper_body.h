// The upper-body rule (DESIGN.md section 6): the square a person's upper body occupies,
// and the fixed mappings from other box shapes (a full-body or half-body detector's box, a
// bundle member's box) onto it. The runtime command, the C API, the trainer and the
// evaluation all take the square from here, so that what a model is trained on, what it is
// scored against and what the pose classifier is given are the same square.
#pragma once

#include "engine/core/box.h"

namespace ubd {

// Side of the upper-body square relative to the person's height (the INRIA pedestrian aspect:
// a 96 px person is 39.4 px wide).
constexpr float kUpperBodySidePerHeight = 0.41f;

// A linear map from a box to its upper-body square:
//   side = side_per_h * h,   top = y + top_per_h * h,   centre x = x + w/2 + dx_per_w * w.
struct UpperBodyMapping {
  double side_per_h = kUpperBodySidePerHeight;
  double top_per_h = 0.0;
  double dx_per_w = 0.0;
};

// The square of `mapping` for `box`: double arithmetic, one rounding to float per field, so
// that a mapping stored as floats (bundle blobs) and one fitted in doubles (evaluation) give
// the same square for the same numbers.
inline Box map_to_upper_body(const Box& box, const UpperBodyMapping& mapping) {
  const double side = mapping.side_per_h * box.h;
  const double cx = box.x + 0.5 * box.w + mapping.dx_per_w * box.w;
  return Box{static_cast<float>(cx - 0.5 * side), static_cast<float>(box.y + mapping.top_per_h * box.h),
             static_cast<float>(side), static_cast<float>(side)};
}

// A person box (head top to feet, e.g. a ground-truth annotation) -> its upper-body square:
// side 0.41 h, top edge at the head top, same centre column. Float arithmetic: the ground
// truth every evaluation result was scored against.
inline Box person_upper_body(const Box& person) {
  const float side = kUpperBodySidePerHeight * person.h;
  const float cx = person.x + 0.5f * person.w;
  return Box{cx - 0.5f * side, person.y, side, side};
}

// The square the pose classifier is given for a detection: a pedestrian-shaped box (taller than
// 1.5 widths; a full-body model's box is 0.41 h wide) gives its top w x w square, which for that
// aspect is person_upper_body(); a square-ish box is the upper body already.
inline Box pose_square(const Box& detection) {
  return detection.h > 1.5f * detection.w ? Box{detection.x, detection.y, detection.w, detection.w} : detection;
}

}  // namespace ubd
