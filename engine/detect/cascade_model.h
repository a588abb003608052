// Read-only view of one plain detector blob (model kind 1): one cascade. The blob's bytes are
// used in place, nothing is copied. DetectorModel (detector_model.h) is what callers open: a
// plain blob is a one-member model, a bundle holds up to four of these views.
//
// open() checks everything the detector relies on beyond the container: the parameter block
// (sizes, shrink, stride, channel and pyramid settings), that every array has T*K entries,
// every split node's feature lies inside the padded window and the channel set, children
// point forward inside their tree (so every walk ends), the depth-2 flag matches the tree
// layout, leaf values are bounded (so scores stay finite) and the fields the format declares
// zero are zero. A model that passes cannot make evaluation read out of bounds.
#pragma once

#include <cstddef>
#include <cstdint>

#include "engine/blob/blob_reader.h"
#include "engine/channels/channel_config.h"
#include "engine/channels/pyramid.h"
#include "engine/core/status.h"
#include "engine/detect/detector_format.h"

namespace ubd {

class CascadeModel {
 public:
  // `data` must stay valid (and unchanged) while the model is used.
  Status open(const void* data, std::size_t size);
  const char* error() const { return reader_.error(); }
  bool valid() const { return params_ != nullptr; }

  const detector_blob::DetectorParams& params() const { return *params_; }
  ChannelConfig channel_config() const;
  PyramidConfig pyramid_config() const;

  int tree_count() const { return params_->tree_count; }
  int nodes_per_tree() const { return params_->nodes_per_tree; }
  int window_cells_h() const { return params_->padded_h / params_->shrink; }
  int window_cells_w() const { return params_->padded_w / params_->shrink; }

  const detector_blob::FeatureRef* features() const { return features_; }
  const float* thresholds() const { return thresholds_; }
  const std::uint32_t* children() const { return children_; }
  const float* values() const { return values_; }
  const float* stage_thresholds() const { return stage_thresholds_; }

 private:
  Status check_params();
  Status check_trees();

  BlobReader reader_;
  const detector_blob::DetectorParams* params_ = nullptr;
  const detector_blob::FeatureRef* features_ = nullptr;
  const float* thresholds_ = nullptr;
  const std::uint32_t* children_ = nullptr;
  const float* values_ = nullptr;
  const float* stage_thresholds_ = nullptr;
};

}  // namespace ubd
