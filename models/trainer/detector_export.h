// The trained model as detector blob data (engine/detect/detector_format.h): complete trees,
// features as (channel, row, col) in the padded window, the window geometry, the channel set
// and the detector pyramid the features were computed with.
#pragma once

#include "models/format/detector_blob.h"
#include "models/trainer/boosted_trees.h"
#include "models/trainer/trainer_config.h"

namespace ubd::train {

DetectorModelData export_detector(const BoostedModel& model, const ChannelConfig& channels, const WindowGeometry& g);

}  // namespace ubd::train
