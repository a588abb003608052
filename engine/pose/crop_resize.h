// Cuts an upper-body box out of a frame and resamples it to a square grey crop.
//
// The box is in the toolbox convention (0-based continuous pixels, engine/core/box.h).
// Output pixel (i, j) of an n x n crop samples the frame bilinearly at the centre of its
// footprint: x = box.x + (j + 0.5) * box.w / n - 0.5 (likewise y), each of the 4 neighbours
// converted to grey first (0.299 R + 0.587 G + 0.114 B; grey frames are used as they are),
// then rounded to uint8. Neighbours outside the frame are clamped to the border, so a box
// that pokes slightly out of the frame (people at the image edge) is still usable.
// Rejected with Status::kBadBox: non-finite values, a side below kMinPoseBoxSide, or less
// than kMinPoseBoxInside of the box's area inside the frame.
#pragma once

#include <cstdint>

#include "engine/core/box.h"
#include "engine/core/image_view.h"
#include "engine/core/status.h"

namespace ubd {

constexpr float kMinPoseBoxSide = 8.0f;    // pixels; below this there is no shoulder to see
constexpr float kMinPoseBoxInside = 0.5f;  // fraction of the box area that must lie in the frame

// Checks a box against a frame (see above) without touching pixels.
Status validate_pose_box(const ImageView& frame, const Box& box);

// Writes n*n bytes (row-major, stride n) to `out`. n >= 1.
Status crop_resize_grey(const ImageView& frame, const Box& box, int n, std::uint8_t* out);

// The same sampling, per colour channel: 3*n*n bytes, BGR interleaved (grey frames give
// B = G = R). The colour option of the pose features (pose_feature_set.h) uses it.
Status crop_resize_bgr(const ImageView& frame, const Box& box, int n, std::uint8_t* out);

// Halves a square grey image (side n, even) by 2x2 means, rounded: the 32 and 16 px scales
// of the multiscale features come from the 64 px crop this way (area-exact, no aliasing).
void halve_grey(const std::uint8_t* in, int n, std::uint8_t* out);

}  // namespace ubd
