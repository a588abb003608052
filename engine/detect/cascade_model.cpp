#include "engine/detect/cascade_model.h"

#include <cmath>

namespace ubd {
namespace {

using detector_blob::DetectorParams;

// Generous sanity bounds: far beyond any real detector, small enough that products of them
// cannot overflow 32-bit offsets.
constexpr int kMaxWindowPixels = 2048;
constexpr int kMaxShrink = 16;
constexpr int kMaxTrees = 1 << 16;
constexpr int kMaxNodesPerTree = 1 << 10;
constexpr int kMaxPad = 1024;
// Boosted leaves are half log-odds, a few units in any trained model. The bound keeps every
// cascade sum finite: kMaxTrees leaves of this size, times a bundle's largest score scale
// (1e6, detector_model.cpp), stay far below FLT_MAX, so no score can become infinite.
constexpr float kMaxLeafMagnitude = 1e4f;
// Power-law exponents of the channel approximation: measured ones are 0 (colour) to about 0.2
// (gradients); beyond a few units pow(scale ratio, -lambda) overflows and the channels of the
// approximated levels would be infinite.
constexpr float kMaxLambdaMagnitude = 4.f;

bool in_range(int v, int lo, int hi) { return v >= lo && v <= hi; }

}  // namespace

Status CascadeModel::open(const void* data, std::size_t size) {
  params_ = nullptr;
  Status s = reader_.open(data, size, blob::kKindDetector);
  if (s != Status::kOk) return s;
  const DetectorParams* params = nullptr;
  std::size_t n = 0;
  if ((s = reader_.section_array(detector_blob::kParams, &params, &n)) != Status::kOk) return s;
  if (n != 1) return reader_.fail("detector: params section holds %zu entries, expected 1", n);
  params_ = params;
  if ((s = check_params()) != Status::kOk || (s = check_trees()) != Status::kOk) {
    params_ = nullptr;
    return s;
  }
  return Status::kOk;
}

Status CascadeModel::check_params() {
  const DetectorParams& p = *params_;
  for (std::int32_t r : p.reserved)
    if (r != 0) return reader_.fail("detector: reserved parameter fields are not zero");
  if (!in_range(p.shrink, 1, kMaxShrink)) return reader_.fail("detector: shrink %d out of range", p.shrink);
  if (!in_range(p.model_h, 1, kMaxWindowPixels) || !in_range(p.model_w, 1, kMaxWindowPixels))
    return reader_.fail("detector: model size %dx%d out of range", p.model_h, p.model_w);
  if (!in_range(p.padded_h, p.model_h, kMaxWindowPixels) || !in_range(p.padded_w, p.model_w, kMaxWindowPixels))
    return reader_.fail("detector: padded window %dx%d smaller than the model or too large", p.padded_h, p.padded_w);
  if (p.padded_h % p.shrink != 0 || p.padded_w % p.shrink != 0)
    return reader_.fail("detector: padded window %dx%d is not a multiple of shrink %d", p.padded_h, p.padded_w,
                        p.shrink);
  if (!in_range(p.stride, p.shrink, kMaxWindowPixels) || p.stride % p.shrink != 0)
    return reader_.fail("detector: stride %d must be a positive multiple of shrink %d", p.stride, p.shrink);
  if (!in_range(p.tree_count, 1, kMaxTrees)) return reader_.fail("detector: %d trees out of range", p.tree_count);
  if (!in_range(p.nodes_per_tree, 1, kMaxNodesPerTree))
    return reader_.fail("detector: %d nodes per tree out of range", p.nodes_per_tree);
  if (p.tree_depth != 0 && !(p.tree_depth == 2 && p.nodes_per_tree == 7))
    return reader_.fail("detector: tree depth %d with %d nodes per tree is not supported", p.tree_depth,
                        p.nodes_per_tree);
  if (!in_range(p.color_mode, 0, 2) || !in_range(p.grad_mag, 0, 1) || !in_range(p.lbp, 0, 1) ||
      !in_range(p.orient_bins, 0, 16))
    return reader_.fail("detector: channel set (colour %d, magnitude %d, %d orientations, lbp %d) invalid",
                        p.color_mode, p.grad_mag, p.orient_bins, p.lbp);
  if (channel_config().channel_count() == 0) return reader_.fail("detector: no channels enabled");
  if (!in_range(p.pre_smooth_radius, 0, 16) || !in_range(p.norm_radius, 0, 32) ||
      !in_range(p.post_smooth_radius, 0, 16) || !(p.norm_const > 0.f && std::isfinite(p.norm_const)))
    return reader_.fail("detector: channel smoothing/normalisation parameters out of range");
  if (!in_range(p.per_octave, 1, PyramidConfig::kMaxLevels) || !in_range(p.approx, 0, 64))
    return reader_.fail("detector: pyramid (%d per octave, %d approximated) out of range", p.per_octave, p.approx);
  if (!in_range(p.octave_up, 0, PyramidConfig::kMaxOctaveUp))
    return reader_.fail("detector: octave_up %d out of range 0..%d (the pyramid's most octaves above the frame)",
                        p.octave_up, PyramidConfig::kMaxOctaveUp);
  const float lambdas[] = {p.lambda_color, p.lambda_magnitude, p.lambda_histogram, p.lambda_lbp};
  for (float lambda : lambdas)
    if (!(std::fabs(lambda) <= kMaxLambdaMagnitude))  // false for NaN too
      return reader_.fail("detector: pyramid lambdas (%g, %g, %g, %g) not finite within +-%g",
                          static_cast<double>(p.lambda_color), static_cast<double>(p.lambda_magnitude),
                          static_cast<double>(p.lambda_histogram), static_cast<double>(p.lambda_lbp),
                          static_cast<double>(kMaxLambdaMagnitude));
  if (!in_range(p.pad_h, 0, kMaxPad) || !in_range(p.pad_w, 0, kMaxPad) || p.pad_h % p.shrink != 0 ||
      p.pad_w % p.shrink != 0)
    return reader_.fail("detector: padding %dx%d must be multiples of shrink in [0, %d]", p.pad_h, p.pad_w, kMaxPad);
  if (!in_range(p.min_h, 1, kMaxWindowPixels) || !in_range(p.min_w, 1, kMaxWindowPixels))
    return reader_.fail("detector: minimum level size %dx%d out of range", p.min_h, p.min_w);
  if (Pyramid::check_config(channel_config(), pyramid_config()) != Status::kOk)
    return reader_.fail("detector: pyramid (%d per octave, %d up, %d approximated) not supported by the pyramid",
                        p.per_octave, p.octave_up, p.approx);
  if (!in_range(p.nms_type, 0, 1) || !in_range(p.nms_overlap_kind, 0, 1) ||
      !(p.nms_overlap >= 0.f && p.nms_overlap <= 1.f) || std::isnan(p.nms_score_threshold))
    return reader_.fail("detector: NMS parameters invalid (type %d, overlap %g)", p.nms_type,
                        static_cast<double>(p.nms_overlap));
  return Status::kOk;
}

Status CascadeModel::check_trees() {
  const DetectorParams& p = *params_;
  const std::size_t nodes = static_cast<std::size_t>(p.tree_count) * p.nodes_per_tree;
  std::size_t n[5] = {};
  Status s;
  if ((s = reader_.section_array(detector_blob::kFeatures, &features_, &n[0])) != Status::kOk ||
      (s = reader_.section_array(detector_blob::kThresholds, &thresholds_, &n[1])) != Status::kOk ||
      (s = reader_.section_array(detector_blob::kChildren, &children_, &n[2])) != Status::kOk ||
      (s = reader_.section_array(detector_blob::kValues, &values_, &n[3])) != Status::kOk ||
      (s = reader_.section_array(detector_blob::kStageThresholds, &stage_thresholds_, &n[4])) != Status::kOk)
    return s;
  for (int i = 0; i < 4; ++i)
    if (n[i] != nodes)
      return reader_.fail("detector: tree section %d holds %zu nodes, expected %d trees x %d = %zu",
                          static_cast<int>(detector_blob::kFeatures) + i, n[i], p.tree_count, p.nodes_per_tree, nodes);
  if (n[4] != static_cast<std::size_t>(p.tree_count))
    return reader_.fail("detector: %zu cascade thresholds for %d trees", n[4], p.tree_count);

  const int channels = channel_config().channel_count();
  const int cells_h = window_cells_h(), cells_w = window_cells_w();
  const std::uint32_t k = static_cast<std::uint32_t>(p.nodes_per_tree);
  for (int t = 0; t < p.tree_count; ++t) {
    if (std::isnan(stage_thresholds_[t])) return reader_.fail("detector: tree %d: cascade threshold is NaN", t);
    const std::size_t base = static_cast<std::size_t>(t) * k;
    for (std::uint32_t node = 0; node < k; ++node) {
      const std::size_t i = base + node;
      const std::uint32_t left = children_[i];
      const detector_blob::FeatureRef& f = features_[i];
      if (f.reserved != 0) return reader_.fail("detector: tree %d node %u: reserved feature field not zero", t, node);
      if (left == 0) {
        if (!(std::fabs(values_[i]) <= kMaxLeafMagnitude))  // false for NaN too
          return reader_.fail("detector: tree %d leaf %u: value %g not finite within +-%g", t, node,
                              static_cast<double>(values_[i]), static_cast<double>(kMaxLeafMagnitude));
        // Leaves have no feature and no threshold: the format stores zeros there.
        if (f.channel != 0 || f.row != 0 || f.col != 0 || thresholds_[i] != 0.f)
          return reader_.fail("detector: tree %d leaf %u: feature or threshold not zero", t, node);
        continue;
      }
      // Children strictly after their parent and both inside the tree: every walk ends.
      if (left <= node || left >= k - 1)
        return reader_.fail("detector: tree %d node %u: child index %u out of range", t, node, left);
      if (f.channel >= channels || f.row >= cells_h || f.col >= cells_w)
        return reader_.fail("detector: tree %d node %u: feature (channel %u, row %u, col %u) outside %d x %d x %d", t,
                            node, f.channel, f.row, f.col, channels, cells_h, cells_w);
      if (!std::isfinite(thresholds_[i]))
        return reader_.fail("detector: tree %d node %u: threshold not finite", t, node);
    }
    if (p.tree_depth == 2) {
      const std::uint32_t* c = children_ + base;
      if (c[0] != 1 || c[1] != 3 || c[2] != 5 || c[3] || c[4] || c[5] || c[6])
        return reader_.fail("detector: tree %d is not a complete depth-2 tree but the model says depth 2", t);
    }
  }
  return Status::kOk;
}

ChannelConfig CascadeModel::channel_config() const {
  const DetectorParams& p = *params_;
  ChannelConfig c;
  c.color = static_cast<ColorMode>(p.color_mode);
  c.grad_mag = p.grad_mag != 0;
  c.orient_bins = p.orient_bins;
  c.lbp = p.lbp != 0;
  c.shrink = p.shrink;
  c.pre_smooth_radius = p.pre_smooth_radius;
  c.norm_radius = p.norm_radius;
  c.norm_const = p.norm_const;
  c.post_smooth_radius = p.post_smooth_radius;
  return c;
}

PyramidConfig CascadeModel::pyramid_config() const {
  const DetectorParams& p = *params_;
  PyramidConfig c;
  c.per_octave = p.per_octave;
  c.octave_up = p.octave_up;
  c.approx = p.approx;
  c.lambda_color = p.lambda_color;
  c.lambda_magnitude = p.lambda_magnitude;
  c.lambda_histogram = p.lambda_histogram;
  c.lambda_lbp = p.lambda_lbp;
  c.pad_h = p.pad_h;
  c.pad_w = p.pad_w;
  c.min_h = p.min_h;
  c.min_w = p.min_w;
  return c;
}

}  // namespace ubd
