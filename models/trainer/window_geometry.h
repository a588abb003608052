// Geometry of the square model window, shared by sampling, scanning and export.
//
// The object is the upper-body square of DESIGN.md section 6 (side 0.41 h of the person).
// Choice (recorded in the model cards): object 40 px inside a 64 px padded window, i.e. 12 px
// (3 cells) of context on every side. 40 px is the size the upper body already has in the
// INRIA crops (0.41 * 96 = 39.4), so positives are cut at native resolution (no blur from
// upsampling); 64 px is the paper's padded window, and the 1.6x context (the toolbox's INRIA
// model uses 1.28 x 1.56) lets the trees see the shoulder outline and the neck/head contrast
// against the background, which a head-and-shoulders square alone cuts off.
//
// Features are computed on a crop larger than the padded window by kMarginCells cells on
// every side and only the central window is kept, so that channel border effects (gradient
// one-sided differences, smoothing) fall outside the window as they do in a full frame.
#pragma once

namespace ubd::train {

struct WindowGeometry {
  int object = 40;       // pixels, the upper-body square side at scale 1
  int padded = 64;       // pixels, classifier window (multiple of shrink)
  int shrink = 4;
  int margin_cells = 2;  // extra context computed and discarded

  int pad() const { return (padded - object) / 2; }                    // pixels of context per side
  int window_cells() const { return padded / shrink; }                 // 16
  int crop() const { return padded + 2 * margin_cells * shrink; }      // 80: pixels of the feature crop
  double crop_per_object() const { return static_cast<double>(crop()) / object; }
};

}  // namespace ubd::train
