// Geometry of the model window, shared by sampling, scanning and export.
//
// Upper body (the default, WindowShape::kUpperBody): the object is the upper-body square of
// DESIGN.md section 6 (side 0.41 h of the person), 40 px inside a 64 px padded window, i.e.
// 12 px (3 cells) of context on every side. 40 px is the size the upper body already has in
// the INRIA crops (0.41 * 96 = 39.4), so positives are cut at native resolution (no blur from
// upsampling); 64 px is the paper's padded window, and the 1.6x context (the toolbox's INRIA
// model uses 1.28 x 1.56) lets the trees see the shoulder outline and the neck/head contrast
// against the background, which a head-and-shoulders square alone cuts off.
//
// Full body (WindowShape::kFullBody, the toolbox AcfInria demo's geometry): object 100 x 41
// (h x w) centred in a 128 x 64 padded window. The padded window is the INRIA 64x128
// normalised window itself (person 96 px tall, head top 16 px below the window top, centred),
// so positives are cut pixel for pixel; the person then fills the object box's height 0.96,
// its head top 2 px (0.02 of the box height) below the box top (training_windows.h). A
// detection box (x, y, w, h) of this model maps to the upper-body square (DESIGN.md section 6)
//   side = 0.41 * 0.96 * h = 0.3936 h,  top = y + 0.02 h,  centre x = x + w / 2.
//
// Half body (WindowShape::kHalfBody): the object is the top half of the person, head top to
// waist, 48 x 40 (h x w) centred in a 72 x 64 padded window (12 px of context on every side,
// the upper-body window's). The robot view (DESIGN.md section 6) keeps every person down to at
// least top + 0.5 h, so this object is always in view; it holds the upper-body square plus
// the chest and arms below it, which fix the scale that a square alone leaves ambiguous (a
// square 0.6x the true one over head and neck scores like the true one). A detection box
// (x, y, w, h) maps to the upper-body square
//   side = 0.41 / 0.5 * h = 0.82 h,  top = y,  centre x = x + w / 2.
//
// Features are computed on a crop larger than the padded window by margin_cells cells on
// every side and only the central window is kept, so that channel border effects (gradient
// one-sided differences, smoothing) fall outside the window as they do in a full frame.
#pragma once

namespace ubd::train {

enum class WindowShape { kUpperBody, kFullBody, kHalfBody };

struct WindowGeometry {
  int object_h = 40, object_w = 40;  // pixels, the object box at scale 1
  int padded_h = 64, padded_w = 64;  // pixels, classifier window (multiples of shrink)
  int shrink = 4;
  int margin_cells = 2;  // extra context computed and discarded
  // Pixels the detector's pyramid pads every frame border with (PyramidConfig pad_h/pad_w):
  // the context of the upper-body window; the full-body model uses the same, so that both
  // can scan one pyramid.
  int frame_pad_h = 12, frame_pad_w = 12;

  bool square() const { return object_h == object_w && padded_h == padded_w; }
  double pad_h() const { return (padded_h - object_h) / 2.0; }  // pixels of context above and below
  double pad_w() const { return (padded_w - object_w) / 2.0; }
  int cells_h() const { return padded_h / shrink; }                    // 16 (upper body), 32 (full body)
  int cells_w() const { return padded_w / shrink; }                    // 16, 16
  int crop_h() const { return padded_h + 2 * margin_cells * shrink; }  // pixels of the feature crop
  int crop_w() const { return padded_w + 2 * margin_cells * shrink; }
};

WindowGeometry window_geometry(WindowShape shape);

// Full-body model: the person's height and head top inside the object box (see above).
constexpr double kFullBodyPersonPerObject = 0.96;
constexpr double kFullBodyHeadTopInObject = 0.02;
// Half-body model: the object box is this fraction of the person's height, from the head top.
constexpr double kHalfBodyObjectPerPerson = 0.5;

}  // namespace ubd::train
