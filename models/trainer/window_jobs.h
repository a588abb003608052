// A batch of windows to cut and describe: each names its image, object square and
// augmentation. Features are computed in parallel, every image decoded once, and written to
// the job's own row, so the result does not depend on the thread count.
#pragma once

#include <string>
#include <vector>

#include "engine/channels/channel_config.h"
#include "engine/channels/pyramid.h"
#include "engine/core/box.h"
#include "models/trainer/window_geometry.h"

namespace ubd::train {

struct WindowJob {
  int image = 0;  // index into the image path list
  Box object;     // object box of the window's aspect (continuous pixels)
  double angle_deg = 0;
  bool mirror = false;
  // Edge cut (WindowFeatures::compute_cut): window cells at the bottom / right of the final
  // (mirrored) window replaced by the pyramid's frame-border padding.
  int cut_bottom = 0, cut_right = 0;
  // > 0: the frame ends at this image row (a frame cutting the person, as the robot's view
  // cuts people at the waist): rows below it do not exist, and the window's cells below it
  // are padded as the detector pads a frame border (see compute_window_features).
  int frame_rows = 0;
};

struct FeatureSetup {
  ChannelConfig channels;
  PyramidConfig pyramid;  // the detector's (lambdas etc.); padding and levels are overridden
  WindowGeometry geometry;
};

// Cells of the window whose centre falls outside the image get 0 in every non-colour channel,
// as the detector's pyramid pads them (DESIGN.md section 3), instead of the features of the
// replicated border pixels the crop holds there: for LBP the two differ completely (a flat
// replicated area is code 8, the padding 0), and windows at frame borders are then scored on
// values the trees never saw. Colour channels are padded by replication in both.
// Appends jobs.size() rows of feature_count floats to *features (sample-major).
bool compute_window_features(const std::vector<std::string>& images, const std::vector<WindowJob>& jobs,
                             const FeatureSetup& setup, int threads, const std::string& label,
                             std::vector<float>* features, std::string* error);

int window_feature_count(const FeatureSetup& setup);

}  // namespace ubd::train
