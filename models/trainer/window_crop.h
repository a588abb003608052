// Cuts the feature crop of one training window out of an image: the object box scaled to
// WindowGeometry::object_h x object_w pixels, with the padded context and the discard margin around it,
// optionally rotated about its centre and mirrored. Pixels outside the image replicate the
// border (as the detector's colour padding does).
#pragma once

#include <opencv2/core.hpp>

#include "engine/core/box.h"
#include "models/trainer/window_geometry.h"

namespace ubd::train {

// `object` is the object box (of the window's aspect) in the image's continuous 0-based
// coordinates. Returns a crop_h() x crop_w() image of the input's type. Downscaling by more than 1.5x averages pixels
// (area resampling) so that far-away windows are not aliased. An unrotated window within 3%
// of scale 1 (the INRIA/MIT positives: 39.4 px squares for a 40 px object) is cut pixel for
// pixel at the nearest integer position, as the detector sees a frame at an exact level:
// bilinear resampling at a fractional offset would blur it, and the LBP channel (computed
// on unsmoothed grey) and the gradients then differ from the runtime's.
// An unrotated window wholly outside the image gives an empty Mat (the caller reports it).
cv::Mat cut_window(const cv::Mat& image, const Box& object, const WindowGeometry& g, double angle_deg = 0.0,
                   bool mirror = false);

}  // namespace ubd::train
