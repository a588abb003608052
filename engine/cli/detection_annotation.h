// The seam between detection and whatever describes a detection further (e.g. the pose
// classifier's orientation): `ubd detect` runs every registered annotator on each frame's
// detections, then writes the JSON fields and drawings they added.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "engine/cli/frame_image.h"
#include "engine/core/box.h"
#include "engine/core/image_view.h"

namespace ubd::cli {

struct AnnotatedDetection {
  Detection detection;
  // Extra members of this detection's JSON object, already encoded, without a leading comma,
  // e.g. "\"pose\":{\"class\":\"NE\",\"score\":0.61}". Empty when there is nothing to add.
  std::string json_fields;
  // Short text drawn next to the box (e.g. "NE"); empty for none.
  std::string label;
};

class DetectionAnnotator {
 public:
  virtual ~DetectionAnnotator() = default;
  // Describes the frame's detections (fills json_fields / label). `frame` views the same
  // pixels as `bgr`. Returns false with `error` when it cannot work on this frame.
  virtual bool annotate(const ImageView& frame, const FrameImage& bgr, std::vector<AnnotatedDetection>* detections,
                        std::string* error) = 0;
  // Draws this annotator's marks for detection `index` of the last annotate() call (the box
  // itself is already drawn).
  virtual void draw(FrameImage& canvas, std::size_t index, const AnnotatedDetection& detection) const {}
};

}  // namespace ubd::cli
