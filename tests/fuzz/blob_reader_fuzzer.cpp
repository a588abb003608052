// libFuzzer target: the blob container reader and the detector model view on arbitrary bytes,
// plain detector blobs and detector bundles alike. The first input byte is a mode: bit 0 set =
// recompute the CRC before reading, so mutations reach the structural checks behind the
// checksum (of a bundle's members too, when bit 1 is set: every member's own CRC is redone
// first). Every member of a model that passes validation is then evaluated on a plane stack
// of exactly one window, with the general-depth kernel: validation must guarantee that
// evaluation stays inside that stack (ASan checks), and its box mapping and calibration must
// give finite numbers (UBSan checks float-to-int nowhere, so check them here).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "engine/blob/blob_format.h"
#include "engine/blob/blob_reader.h"
#include "engine/blob/crc32.h"
#include "engine/detect/bundle_format.h"
#include "engine/detect/detector_model.h"
#include "simd/cascade_kernels.h"
#include "tests/fuzz/fuzz_blob_input.h"

namespace {

void evaluate_one_window(const ubd::CascadeModel& m) {
  const int channels = m.channel_config().channel_count();
  const int h = m.window_cells_h(), w = m.window_cells_w();
  const std::size_t nodes = static_cast<std::size_t>(m.tree_count()) * m.nodes_per_tree();
  std::vector<float> planes(static_cast<std::size_t>(channels) * h * w, 0.5f);
  std::vector<std::uint32_t> offsets(nodes, 0);
  for (std::size_t i = 0; i < nodes; ++i) {
    if (m.children()[i] == 0) continue;
    const auto& f = m.features()[i];
    offsets[i] = static_cast<std::uint32_t>((static_cast<std::size_t>(f.channel) * h + f.row) * w + f.col);
  }
  ubd::CascadeGeneralModel g;
  g.offsets = offsets.data();
  g.thresholds = m.thresholds();
  g.children = m.children();
  g.values = m.values();
  g.stage_thresholds = m.stage_thresholds();
  g.tree_count = m.tree_count();
  g.nodes_per_tree = m.nodes_per_tree();
  ubd::CascadeGrid grid;
  grid.origin = planes.data();
  grid.rows = grid.cols = 1;
  grid.row_step = w;
  grid.col_step = 1;
  ubd::CascadeHit hit;
  ubd::scalar::cascade_general(g, grid, &hit, 1);
}

void evaluate(const ubd::DetectorModel& model) {
  for (int i = 0; i < model.member_count(); ++i) {
    evaluate_one_window(model.member(i));
    const ubd::MemberMapping& map = model.mapping(i);
    const ubd::Box b = map.map(ubd::Box{10.f, 20.f, 41.f, 100.f});
    const float score = map.calibrate(3.5f);
    if (!std::isfinite(b.x) || !std::isfinite(b.y) || !std::isfinite(b.w) || !std::isfinite(score) || b.w <= 0)
      __builtin_trap();  // validation let a mapping through that breaks the boxes
  }
}

// Redoes the CRC of every member blob a bundle's tables point at (where they lie inside the
// input), so mutations of the members' insides reach their structural checks.
void reseal_members(std::uint8_t* bytes, std::size_t size) {
  ubd::BlobReader outer;
  if (outer.open(bytes, size, ubd::blob::kKindDetectorBundle) != ubd::Status::kOk) return;
  const ubd::bundle_blob::BundleMember* table = nullptr;
  const std::uint8_t* blobs = nullptr;
  std::size_t members = 0, blob_bytes = 0;
  if (outer.section_array(ubd::bundle_blob::kMembers, &table, &members) != ubd::Status::kOk ||
      outer.section_array(ubd::bundle_blob::kMemberBlobs, &blobs, &blob_bytes) != ubd::Status::kOk)
    return;
  auto* writable = bytes + (blobs - bytes);
  for (std::size_t i = 0; i < members && i < ubd::bundle_blob::kMaxMembers; ++i) {
    const std::uint64_t at = table[i].offset, n = table[i].size;
    if (at > blob_bytes || n > blob_bytes - at || n < ubd::blob::kHeaderBytes) continue;
    ubd::fuzz::reseal_crc(writable + at, n);
  }
  ubd::fuzz::reseal_crc(bytes, size);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  ubd::fuzz::FuzzBlob blob(data, size);
  std::uint8_t* bytes = blob.bytes();
  size = blob.size();
  if (blob.resealed() && (blob.mode() & 2)) reseal_members(bytes, size);

  ubd::BlobReader reader;
  if (reader.open(bytes, size, 0) == ubd::Status::kOk) {
    for (int i = 0; i < reader.section_count(); ++i) {
      const ubd::BlobSection s = reader.section_at(i);
      volatile std::uint8_t sink = 0;
      if (s.bytes) sink = s.data[0] ^ s.data[s.bytes - 1];  // every section lies inside the input
      (void)sink;
    }
  }
  ubd::DetectorModel model;
  if (model.open(bytes, size) == ubd::Status::kOk) evaluate(model);
  return 0;
}
