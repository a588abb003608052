#include "models/trainer/detector_export.h"

#include "models/trainer/window_features.h"

namespace ubd::train {

DetectorModelData export_detector(const BoostedModel& model, const ChannelConfig& ch, const WindowGeometry& g) {
  const int depth = model.trees.empty() ? 2 : model.trees[0].depth;
  const int splits = (1 << depth) - 1, nodes = 2 * splits + 1;
  DetectorModelData d;
  detector_blob::DetectorParams& p = d.params;
  p = default_detector_params();
  p.model_h = g.object_h;
  p.model_w = g.object_w;
  p.padded_h = g.padded_h;
  p.padded_w = g.padded_w;
  p.stride = ch.shrink;
  p.tree_count = static_cast<std::int32_t>(model.trees.size());
  p.nodes_per_tree = nodes;
  p.tree_depth = depth == 2 ? 2 : 0;  // 2 selects the engine's depth-2 kernels; 0 is its general walk
  p.color_mode = static_cast<std::int32_t>(ch.color);
  p.grad_mag = ch.grad_mag ? 1 : 0;
  p.orient_bins = ch.orient_bins;
  p.lbp = ch.lbp ? 1 : 0;
  p.shrink = ch.shrink;
  p.pre_smooth_radius = ch.pre_smooth_radius;
  p.norm_radius = ch.norm_radius;
  p.norm_const = ch.norm_const;
  p.post_smooth_radius = ch.post_smooth_radius;
  const PyramidConfig pyr = detector_pyramid(g);
  p.per_octave = pyr.per_octave;
  p.octave_up = pyr.octave_up;
  p.approx = pyr.approx;
  p.lambda_color = pyr.lambda_color;
  p.lambda_magnitude = pyr.lambda_magnitude;
  p.lambda_histogram = pyr.lambda_histogram;
  p.lambda_lbp = pyr.lambda_lbp;
  p.pad_h = pyr.pad_h;
  p.pad_w = pyr.pad_w;
  p.min_h = pyr.min_h;
  p.min_w = pyr.min_w;

  for (std::size_t ti = 0; ti < model.trees.size(); ++ti) {
    const BoostedTree& t = model.trees[ti];
    d.stage_thresholds.push_back(model.stage_threshold(ti));
    // Node order: the splits in level order (node n's children are 2n+1, 2n+2), then the leaves.
    for (int n = 0; n < nodes; ++n) {
      if (n < splits) {
        d.children.push_back(static_cast<std::uint32_t>(2 * n + 1));
        const FeaturePosition fp = feature_position(t.feature[n], g.cells_h(), g.cells_w());
        d.features.push_back(detector_blob::FeatureRef{static_cast<std::uint16_t>(fp.channel),
                                                       static_cast<std::uint16_t>(fp.row),
                                                       static_cast<std::uint16_t>(fp.col), 0});
        d.thresholds.push_back(t.threshold[n]);
        d.values.push_back(0.f);
      } else {
        d.children.push_back(0);
        d.features.push_back(detector_blob::FeatureRef{0, 0, 0, 0});
        d.thresholds.push_back(0.f);
        d.values.push_back(t.leaf[n - splits]);
      }
    }
  }
  return d;
}

}  // namespace ubd::train
