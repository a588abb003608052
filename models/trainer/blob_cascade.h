// An existing detector blob's cascade, seen from the trainer's side: its trees traced over
// the trainer's window feature rows (the running score after every tree, as the engine sums
// it), the check that the blob was made for a trainer window shape, and new stage thresholds
// written into a copy of the blob with every other byte left as it was.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/detect/cascade_model.h"
#include "models/trainer/cascade_calibration.h"
#include "models/trainer/window_geometry.h"

namespace ubd::train {

// The blob's trees, of any layout, walked as the engine walks them (left when feature <
// threshold), over rows of geometry.cells_h() * cells_w() * channels floats indexed as
// window_features.h says. `model` and `rows` must outlive this.
class BlobCascadeTraces : public ScoreTraces {
 public:
  BlobCascadeTraces(const CascadeModel& model, const WindowGeometry& g, const std::vector<float>& rows);
  std::size_t samples() const override { return feature_count_ ? rows_.size() / feature_count_ : 0; }
  std::size_t stages() const override { return static_cast<std::size_t>(model_.tree_count()); }
  void trace(std::size_t i, float* running_scores) const override;

 private:
  const CascadeModel& model_;
  const std::vector<float>& rows_;
  std::size_t feature_count_ = 0;
  std::vector<std::uint32_t> node_feature_;  // per node: the row index of its feature
};

// Refuses (naming the first difference) a blob whose window or padding is not the geometry's.
bool check_blob_geometry(const CascadeModel& model, const WindowGeometry& g, std::string* error);

// The blob's stage thresholds replaced in place by `thresholds` (one per tree) and its CRC
// re-computed; the engine re-opens the result. Plain detector blobs only (not bundles).
bool replace_stage_thresholds(std::vector<std::uint8_t>* blob, const std::vector<float>& thresholds,
                              std::string* error);

}  // namespace ubd::train
