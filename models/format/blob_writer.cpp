#include "models/format/blob_writer.h"

#include <cstddef>
#include <cstdio>
#include <cstring>

#include "engine/blob/crc32.h"
#include "engine/cli/output_file.h"

namespace ubd {
namespace {

std::uint64_t align_up(std::uint64_t n) { return (n + blob::kAlignment - 1) / blob::kAlignment * blob::kAlignment; }

}  // namespace

bool BlobWriter::add_section(std::uint32_t id, std::uint32_t element_size, const void* data, std::uint64_t count) {
  if (element_size == 0 || sections_.size() >= blob::kMaxSections) return false;
  for (const Pending& p : sections_)
    if (p.id == id) return false;
  Pending p{id, element_size, count, {}};
  const auto* src = static_cast<const std::uint8_t*>(data);
  if (count > 0) p.bytes.assign(src, src + count * element_size);
  sections_.push_back(std::move(p));
  return true;
}

std::vector<std::uint8_t> BlobWriter::finish() const {
  const std::uint64_t table_end = blob::kHeaderBytes + sections_.size() * blob::kSectionEntryBytes;
  std::vector<blob::BlobSectionEntry> entries;
  std::uint64_t cursor = align_up(table_end);
  for (const Pending& p : sections_) {
    blob::BlobSectionEntry e{};
    e.id = p.id;
    e.element_size = p.element_size;
    e.offset = cursor;
    e.count = p.count;
    entries.push_back(e);
    cursor = align_up(cursor + p.bytes.size());
  }
  std::vector<std::uint8_t> out(cursor, 0);

  blob::BlobHeader h{};
  std::memcpy(h.magic, blob::kMagic, sizeof h.magic);
  h.format_version = blob::kFormatVersion;
  h.model_kind = kind_;
  h.total_size = out.size();
  h.section_count = static_cast<std::uint32_t>(sections_.size());
  h.section_table_offset = blob::kHeaderBytes;
  std::memcpy(out.data(), &h, sizeof h);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    std::memcpy(out.data() + blob::kHeaderBytes + i * blob::kSectionEntryBytes, &entries[i], sizeof entries[i]);
    if (!sections_[i].bytes.empty())
      std::memcpy(out.data() + entries[i].offset, sections_[i].bytes.data(), sections_[i].bytes.size());
  }
  reseal_blob_crc(&out);
  return out;
}

bool BlobWriter::write_file(const std::string& path, std::string* error) const {
  // Complete or absent: a temporary file beside `path`, renamed when whole.
  const std::vector<std::uint8_t> bytes = finish();
  std::string why;
  if (!cli::write_file_atomically(path, std::string(bytes.begin(), bytes.end()), &why)) {
    if (error) *error = why;
    return false;
  }
  return true;
}

void reseal_blob_crc(std::vector<std::uint8_t>* blob) {
  if (blob->size() < blob::kHeaderBytes) return;
  const std::uint32_t crc = crc32(blob->data() + blob::kCrcStart, blob->size() - blob::kCrcStart);
  std::memcpy(blob->data() + offsetof(blob::BlobHeader, payload_crc32), &crc, sizeof crc);
}

}  // namespace ubd
