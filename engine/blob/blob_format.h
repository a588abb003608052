// On-disk layout of the ubd model blob container (models/format/BLOB_FORMAT.md is the spec).
//
//   [0, 64)            BlobHeader
//   [64, 64 + 32*n)    n BlobSectionEntry, the section table
//   ...                sections, each starting on a 64-byte boundary, in table order
//   total_size         end of the blob (a multiple of 64)
// All integers and floats are little-endian. The CRC covers every byte after its own field
// (offset kCrcStart to the end), so section_count and the table are protected too.
// Shared by the reader (engine) and the writer (models/format), so the two cannot drift.
#pragma once

#include <cstddef>
#include <cstdint>

namespace ubd::blob {

constexpr char kMagic[8] = {'U', 'B', 'D', 'B', 'L', 'O', 'B', '\0'};
constexpr std::uint32_t kFormatVersion = 1;
constexpr std::uint32_t kAlignment = 64;    // header, table start and every section
constexpr std::uint32_t kMaxSections = 64;  // more is certainly a corrupt table
constexpr std::uint32_t kHeaderBytes = 64;
constexpr std::uint32_t kSectionEntryBytes = 32;
constexpr std::uint32_t kCrcStart = 28;  // first byte covered by payload_crc32

// Model kinds. The container does not interpret them; a model view asks for its own kind.
constexpr std::uint32_t kKindDetector = 1;
constexpr std::uint32_t kKindPoseClassifier = 2;
constexpr std::uint32_t kKindDetectorBundle = 3;  // 1..4 detector blobs over one pyramid

struct BlobHeader {
  char magic[8];                 // kMagic
  std::uint32_t format_version;  // kFormatVersion
  std::uint32_t model_kind;      // kKind*
  std::uint64_t total_size;      // bytes of the whole blob, header included
  std::uint32_t payload_crc32;   // CRC-32 of bytes [kCrcStart, total_size)
  std::uint32_t section_count;
  std::uint64_t section_table_offset;  // == kHeaderBytes in version 1
  std::uint8_t reserved[24];           // zero
};
static_assert(sizeof(BlobHeader) == kHeaderBytes, "header layout");
static_assert(offsetof(BlobHeader, section_count) == kCrcStart, "CRC starts right after its own field");

struct BlobSectionEntry {
  std::uint32_t id;            // meaning defined by the model kind; unique within a blob
  std::uint32_t element_size;  // bytes per element (1 for raw bytes)
  std::uint64_t offset;        // from the start of the blob, multiple of kAlignment
  std::uint64_t count;         // number of elements; bytes = count * element_size
  std::uint64_t reserved;      // zero
};
static_assert(sizeof(BlobSectionEntry) == kSectionEntryBytes, "section entry layout");

}  // namespace ubd::blob
