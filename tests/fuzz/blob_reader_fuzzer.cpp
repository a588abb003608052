// libFuzzer target: the blob container reader and the detector model view on arbitrary bytes.
// The first input byte is a mode: bit 0 set = recompute the CRC before reading, so mutations
// reach the structural checks behind the checksum. A model that passes validation is then
// evaluated on a zero-filled plane stack of exactly one window, with the general-depth
// kernel: validation must guarantee that evaluation stays inside that stack (ASan checks).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "engine/blob/blob_format.h"
#include "engine/blob/blob_reader.h"
#include "engine/blob/crc32.h"
#include "engine/detect/detector_model.h"
#include "simd/cascade_kernels.h"

namespace {

void evaluate_one_window(const ubd::DetectorModel& m) {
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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const bool reseal = data[0] & 1;
  ++data;
  --size;
  // Blobs are used in place from aligned memory (mmap, linked arrays): give the reader that.
  std::vector<std::uint64_t> storage(size / 8 + 1);
  auto* bytes = reinterpret_cast<std::uint8_t*>(storage.data());
  if (size) std::memcpy(bytes, data, size);
  if (reseal && size >= ubd::blob::kHeaderBytes) {
    const std::uint32_t crc = ubd::crc32(bytes + ubd::blob::kCrcStart, size - ubd::blob::kCrcStart);
    std::memcpy(bytes + 24, &crc, 4);
  }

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
  if (model.open(bytes, size) == ubd::Status::kOk) evaluate_one_window(model);
  return 0;
}
