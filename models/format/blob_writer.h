// Offline side of the model blob container: collects sections, lays them out 64-byte
// aligned, checksums the payload and writes the bytes that BlobReader accepts.
//
// USAGE
//   BlobWriter w(blob::kKindDetector);
//   w.add_array(kSectionThresholds, thresholds);         // std::vector<float>
//   w.add_struct(kSectionParams, params);                // one trivially copyable struct
//   std::vector<std::uint8_t> bytes = w.finish();
//   w.write_file("model.ubm", &error);
// Generic over section ids and model kind: every model type (detector, pose classifier)
// defines its own ids and element layouts on top of this.
#pragma once

#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "engine/blob/blob_format.h"

namespace ubd {

class BlobWriter {
 public:
  explicit BlobWriter(std::uint32_t model_kind) : kind_(model_kind) {}

  // Adds a section of `count` elements of `element_size` bytes copied from `data`.
  // Returns false (and adds nothing) on a duplicate id, element_size 0 or too many sections.
  bool add_section(std::uint32_t id, std::uint32_t element_size, const void* data, std::uint64_t count);

  template <typename T>
  bool add_array(std::uint32_t id, const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable<T>::value, "sections hold plain data");
    return add_section(id, sizeof(T), values.data(), values.size());
  }
  template <typename T>
  bool add_struct(std::uint32_t id, const T& value) {
    static_assert(std::is_trivially_copyable<T>::value, "sections hold plain data");
    return add_section(id, sizeof(T), &value, 1);
  }

  // The complete blob: header, section table, sections (zero padding between them).
  std::vector<std::uint8_t> finish() const;
  bool write_file(const std::string& path, std::string* error) const;

 private:
  struct Pending {
    std::uint32_t id;
    std::uint32_t element_size;
    std::uint64_t count;
    std::vector<std::uint8_t> bytes;
  };
  std::uint32_t kind_;
  std::vector<Pending> sections_;
};

// Recomputes the header CRC of a blob in memory (after deliberate edits, e.g. in tests
// that forge a structurally bad but correctly checksummed blob).
void reseal_blob_crc(std::vector<std::uint8_t>* blob);

}  // namespace ubd
