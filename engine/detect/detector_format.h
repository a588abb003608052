// Sections of a detector blob (model kind blob::kKindDetector). Spec: models/format/BLOB_FORMAT.md.
//
// Trees are stored in one flat node array: tree t owns nodes [t*K, (t+1)*K), K = nodes_per_tree.
// Node n of a tree is a split when children[n] != 0: children[n] is the tree-local index of its
// left child (right = left + 1, both > n), the feature is features[n] and the walk goes left
// when feature < thresholds[n]. Otherwise n is a leaf and values[n] is its score.
#pragma once

#include <cstdint>

namespace ubd::detector_blob {

enum SectionId : std::uint32_t {
  kParams = 1,           // one DetectorParams
  kFeatures = 2,         // FeatureRef[T*K]      (leaves: all zero)
  kThresholds = 3,       // float[T*K]           (leaves: 0)
  kChildren = 4,         // uint32[T*K]          0 = leaf
  kValues = 5,           // float[T*K]           leaf scores (calibrated); splits: unused
  kStageThresholds = 6,  // float[T]             reject the window once the running score <= this
};

// A lookup inside the padded model window, on the aggregated (shrunk) grid.
struct FeatureRef {
  std::uint16_t channel;
  std::uint16_t row;  // 0 .. padded_h/shrink - 1
  std::uint16_t col;  // 0 .. padded_w/shrink - 1
  std::uint16_t reserved;
};
static_assert(sizeof(FeatureRef) == 8, "FeatureRef layout");

enum class NmsType : std::int32_t { kNone = 0, kGreedyMax = 1 };
enum class NmsOverlap : std::int32_t { kUnion = 0, kMin = 1 };

// Everything detection needs besides the trees. Only 4-byte fields: no padding surprises.
struct DetectorParams {
  // Window geometry (pixels).
  std::int32_t model_h, model_w;    // object size (toolbox modelDs)
  std::int32_t padded_h, padded_w;  // classifier window incl. context (modelDsPad)
  std::int32_t stride;              // pixels between windows; multiple of shrink

  // Trees.
  std::int32_t tree_count;
  std::int32_t nodes_per_tree;
  std::int32_t tree_depth;  // 2: every tree is a complete depth-2 tree (fast path); 0: any

  // Channels (ChannelConfig).
  std::int32_t color_mode;  // ColorMode
  std::int32_t grad_mag;    // 0/1
  std::int32_t orient_bins;
  std::int32_t lbp;  // 0/1
  std::int32_t shrink;
  std::int32_t pre_smooth_radius;
  std::int32_t norm_radius;
  float norm_const;
  std::int32_t post_smooth_radius;

  // Pyramid (PyramidConfig).
  std::int32_t per_octave;
  std::int32_t octave_up;
  std::int32_t approx;
  float lambda_color, lambda_magnitude, lambda_histogram, lambda_lbp;
  std::int32_t pad_h, pad_w;  // pixels of channel padding per side
  std::int32_t min_h, min_w;  // smallest image a level may have (pixels)

  // Non-maximum suppression.
  std::int32_t nms_type;          // NmsType
  std::int32_t nms_overlap_kind;  // NmsOverlap: denominator of the overlap
  float nms_overlap;              // suppress when overlap > this
  float nms_score_threshold;      // drop boxes scoring <= this before NMS (-inf: keep all)

  std::int32_t reserved[8];  // zero
};
static_assert(sizeof(DetectorParams) == 4 * 40, "DetectorParams layout");

}  // namespace ubd::detector_blob
