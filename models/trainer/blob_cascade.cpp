#include "models/trainer/blob_cascade.h"

#include <cstring>

#include "engine/blob/blob_format.h"
#include "engine/blob/crc32.h"

namespace ubd::train {

BlobCascadeTraces::BlobCascadeTraces(const CascadeModel& model, const WindowGeometry& g, const std::vector<float>& rows)
    : model_(model), rows_(rows) {
  const std::size_t cells_h = static_cast<std::size_t>(g.cells_h()), cells_w = static_cast<std::size_t>(g.cells_w());
  feature_count_ = static_cast<std::size_t>(model.channel_config().channel_count()) * cells_h * cells_w;
  const std::size_t nodes = static_cast<std::size_t>(model.tree_count()) * model.nodes_per_tree();
  node_feature_.resize(nodes);
  for (std::size_t n = 0; n < nodes; ++n) {
    const detector_blob::FeatureRef& f = model.features()[n];
    node_feature_[n] = static_cast<std::uint32_t>((f.channel * cells_h + f.row) * cells_w + f.col);
  }
}

void BlobCascadeTraces::trace(std::size_t i, float* h) const {
  const float* row = rows_.data() + i * feature_count_;
  const std::size_t K = static_cast<std::size_t>(model_.nodes_per_tree());
  const std::uint32_t* children = model_.children();
  const float* split = model_.thresholds();
  const float* values = model_.values();
  float sum = 0;
  for (std::size_t t = 0; t < stages(); ++t) {
    const std::size_t base = t * K;
    std::size_t n = 0;  // CascadeModel checked that children point forward inside the tree
    while (children[base + n] != 0) n = children[base + n] + (row[node_feature_[base + n]] < split[base + n] ? 0 : 1);
    sum += values[base + n];
    h[t] = sum;
  }
}

bool check_blob_geometry(const CascadeModel& m, const WindowGeometry& g, std::string* error) {
  const detector_blob::DetectorParams& p = m.params();
  auto differs = [&](const char* what, int blob, int shape) {
    *error = std::string(what) + " is " + std::to_string(blob) + " in the blob, " + std::to_string(shape) +
             " for this shape";
    return false;
  };
  if (p.model_h != g.object_h) return differs("object height", p.model_h, g.object_h);
  if (p.model_w != g.object_w) return differs("object width", p.model_w, g.object_w);
  if (p.padded_h != g.padded_h) return differs("padded height", p.padded_h, g.padded_h);
  if (p.padded_w != g.padded_w) return differs("padded width", p.padded_w, g.padded_w);
  if (p.shrink != g.shrink) return differs("shrink", p.shrink, g.shrink);
  if (p.pad_h != g.frame_pad_h) return differs("frame padding (rows)", p.pad_h, g.frame_pad_h);
  if (p.pad_w != g.frame_pad_w) return differs("frame padding (columns)", p.pad_w, g.frame_pad_w);
  return true;
}

bool replace_stage_thresholds(std::vector<std::uint8_t>* blob, const std::vector<float>& thresholds,
                              std::string* error) {
  CascadeModel m;
  if (m.open(blob->data(), blob->size()) != Status::kOk) return *error = m.error(), false;
  if (thresholds.size() != static_cast<std::size_t>(m.tree_count()))
    return *error = "expected " + std::to_string(m.tree_count()) + " stage thresholds, got " +
                    std::to_string(thresholds.size()),
           false;
  // The section is a view into the bytes: its offset is where the thresholds live.
  const std::size_t offset = static_cast<std::size_t>(reinterpret_cast<const std::uint8_t*>(m.stage_thresholds()) -
                                                      blob->data());
  std::memcpy(blob->data() + offset, thresholds.data(), thresholds.size() * sizeof(float));
  const std::uint32_t crc = crc32(blob->data() + blob::kCrcStart, blob->size() - blob::kCrcStart);
  std::memcpy(blob->data() + offsetof(blob::BlobHeader, payload_crc32), &crc, sizeof crc);
  CascadeModel check;
  if (check.open(blob->data(), blob->size()) != Status::kOk) return *error = check.error(), false;
  return true;
}

}  // namespace ubd::train
