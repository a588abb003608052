#include "engine/blob/blob_reader.h"

#include <cstdarg>
#include <cstdio>
#include <cstring>

#include "engine/blob/crc32.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "blobs are little-endian and used in place: a big-endian port needs a byte-swapping reader");

namespace ubd {
namespace {

using blob::BlobHeader;
using blob::BlobSectionEntry;

BlobSectionEntry entry_at(const std::uint8_t* table, std::uint32_t i) {
  BlobSectionEntry e;
  std::memcpy(&e, table + static_cast<std::size_t>(i) * blob::kSectionEntryBytes, sizeof e);
  return e;
}

bool all_zero(const std::uint8_t* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (p[i] != 0) return false;
  return true;
}

}  // namespace

Status BlobReader::fail(const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  std::vsnprintf(error_, sizeof error_, format, args);
  va_end(args);
  return Status::kBadModel;
}

void BlobReader::clear() {
  data_ = nullptr;
  size_ = 0;
  kind_ = version_ = section_count_ = 0;
  table_ = nullptr;
}

Status BlobReader::open(const void* data, std::size_t size, std::uint32_t expected_kind) {
  clear();
  error_[0] = '\0';
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  if (bytes == nullptr) return fail("blob: no data (null pointer)");
  if (size < blob::kHeaderBytes)
    return fail("blob: %zu bytes is smaller than the %u-byte header (truncated?)", size, blob::kHeaderBytes);

  BlobHeader h;
  std::memcpy(&h, bytes, sizeof h);
  if (std::memcmp(h.magic, blob::kMagic, sizeof h.magic) != 0) return fail("blob: bad magic (not a ubd model blob)");
  if (h.format_version != blob::kFormatVersion)
    return fail("blob: format version %u, this engine reads version %u", h.format_version, blob::kFormatVersion);
  if (expected_kind != 0 && h.model_kind != expected_kind)
    return fail("blob: model kind %u, expected %u", h.model_kind, expected_kind);
  if (h.total_size != size)
    return fail("blob: header says %llu bytes but %zu are present (truncated or padded)",
                static_cast<unsigned long long>(h.total_size), size);
  if (h.total_size % blob::kAlignment != 0)
    return fail("blob: total size %zu is not a multiple of %u", size, blob::kAlignment);
  if (!all_zero(h.reserved, sizeof h.reserved)) return fail("blob: reserved header bytes are not zero");
  if (h.section_table_offset != blob::kHeaderBytes)
    return fail("blob: section table at offset %llu, expected %u",
                static_cast<unsigned long long>(h.section_table_offset), blob::kHeaderBytes);
  if (h.section_count > blob::kMaxSections)
    return fail("blob: %u sections, at most %u allowed", h.section_count, blob::kMaxSections);
  const std::size_t table_end = blob::kHeaderBytes +
                                static_cast<std::size_t>(h.section_count) * blob::kSectionEntryBytes;
  if (table_end > size) return fail("blob: section table (%u entries) runs past the end", h.section_count);

  // Sections lie in table order, 64-byte aligned, inside the blob, after the table, disjoint.
  const std::uint8_t* table = bytes + blob::kHeaderBytes;
  std::uint64_t previous_end = table_end;
  for (std::uint32_t i = 0; i < h.section_count; ++i) {
    const BlobSectionEntry e = entry_at(table, i);
    if (e.reserved != 0) return fail("blob: section %u (id %u): reserved field not zero", i, e.id);
    if (e.element_size == 0) return fail("blob: section %u (id %u): element size 0", i, e.id);
    if (e.offset % blob::kAlignment != 0)
      return fail("blob: section %u (id %u): offset %llu not %u-byte aligned", i, e.id,
                  static_cast<unsigned long long>(e.offset), blob::kAlignment);
    if (e.offset < previous_end)
      return fail("blob: section %u (id %u): offset %llu overlaps the table or the previous section", i, e.id,
                  static_cast<unsigned long long>(e.offset));
    if (e.offset > size) return fail("blob: section %u (id %u): offset past the end (truncated?)", i, e.id);
    const std::uint64_t room = size - e.offset;
    if (e.count > room / e.element_size)
      return fail("blob: section %u (id %u): %llu elements of %u bytes do not fit in the blob", i, e.id,
                  static_cast<unsigned long long>(e.count), e.element_size);
    for (std::uint32_t j = 0; j < i; ++j)
      if (entry_at(table, j).id == e.id) return fail("blob: section id %u appears twice", e.id);
    previous_end = e.offset + e.count * e.element_size;
  }

  const std::uint32_t crc = crc32(bytes + blob::kCrcStart, size - blob::kCrcStart);
  if (crc != h.payload_crc32)
    return fail("blob: CRC mismatch (stored %08x, computed %08x): corrupted", h.payload_crc32, crc);

  data_ = bytes;
  size_ = size;
  kind_ = h.model_kind;
  version_ = h.format_version;
  section_count_ = h.section_count;
  table_ = table;
  return Status::kOk;
}

BlobSection BlobReader::section_at(int index) const {
  BlobSection s;
  if (!valid() || index < 0 || static_cast<std::uint32_t>(index) >= section_count_) return s;
  const BlobSectionEntry e = entry_at(table_, static_cast<std::uint32_t>(index));
  s.id = e.id;
  s.element_size = e.element_size;
  s.count = e.count;
  s.bytes = static_cast<std::size_t>(e.count * e.element_size);
  s.data = data_ + e.offset;
  return s;
}

bool BlobReader::find(std::uint32_t id, BlobSection* out) const {
  for (std::uint32_t i = 0; i < section_count_; ++i) {
    const BlobSection s = section_at(static_cast<int>(i));
    if (s.id == id) {
      *out = s;
      return true;
    }
  }
  return false;
}

Status BlobReader::typed_section(std::uint32_t id, std::size_t element_size, std::size_t alignment, const void** out,
                                 std::size_t* count) {
  *out = nullptr;
  *count = 0;
  if (!valid()) return fail("blob: not open");
  BlobSection s;
  if (!find(id, &s)) return fail("blob: required section id %u is missing", id);
  if (s.element_size != element_size)
    return fail("blob: section id %u has %u-byte elements, expected %zu", id, s.element_size, element_size);
  if (reinterpret_cast<std::uintptr_t>(s.data) % alignment != 0)
    return fail("blob: section id %u is not %zu-byte aligned in memory (blob buffer misaligned)", id, alignment);
  *out = s.data;
  *count = static_cast<std::size_t>(s.count);
  return Status::kOk;
}

}  // namespace ubd
