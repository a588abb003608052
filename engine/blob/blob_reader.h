// Reader of the flat model blob container, used in place (mapped file or const array).
//
// USAGE
//   BlobReader blob;
//   if (blob.open(data, size, blob::kKindDetector) != Status::kOk) puts(blob.error());
//   const float* thr; std::size_t n;
//   blob.section_array(kMySection, &thr, &n);       // typed, checked, no copy
// open() validates everything the container promises before anything is used: magic,
// version, kind, sizes, the section table (offsets, alignment, bounds, overlap, unique ids,
// count * element_size overflow) and the CRC. It never allocates and never reads outside
// [data, data + size). The reader points into the caller's memory, which must outlive it.
// Thread-safe after open() (read-only).
#pragma once

#include <cstddef>
#include <cstdint>

#include "engine/blob/blob_format.h"
#include "engine/core/status.h"

namespace ubd {

struct BlobSection {
  std::uint32_t id = 0;
  std::uint32_t element_size = 0;
  std::uint64_t count = 0;
  std::size_t bytes = 0;
  const std::uint8_t* data = nullptr;
};

class BlobReader {
 public:
  static constexpr std::size_t kErrorCapacity = 192;

  // Validates the blob and keeps a view of it. On failure returns Status::kBadModel and
  // error() says what is wrong; the reader is then empty.
  Status open(const void* data, std::size_t size, std::uint32_t expected_kind);

  bool valid() const { return data_ != nullptr; }
  std::uint32_t model_kind() const { return kind_; }
  std::uint32_t format_version() const { return version_; }
  std::size_t size() const { return size_; }
  int section_count() const { return static_cast<int>(section_count_); }
  BlobSection section_at(int index) const;

  // Looks a section up by id; false when the blob has none.
  bool find(std::uint32_t id, BlobSection* out) const;

  // A required section viewed as an array of T: checks presence, element size and the
  // alignment of the data for T. On failure sets error() and returns kBadModel.
  template <typename T>
  Status section_array(std::uint32_t id, const T** out, std::size_t* count) {
    const void* p = nullptr;
    const Status s = typed_section(id, sizeof(T), alignof(T), &p, count);
    *out = static_cast<const T*>(p);
    return s;
  }

  // Message of the last failure ("" when none). Model views add their own messages here.
  const char* error() const { return error_; }
  // printf-style; always returns kBadModel, so callers can `return reader.fail(...)`.
  Status fail(const char* format, ...) __attribute__((format(printf, 2, 3)));

 private:
  Status typed_section(std::uint32_t id, std::size_t element_size, std::size_t alignment, const void** out,
                       std::size_t* count);
  void clear();

  const std::uint8_t* data_ = nullptr;
  std::size_t size_ = 0;
  std::uint32_t kind_ = 0;
  std::uint32_t version_ = 0;
  std::uint32_t section_count_ = 0;
  const std::uint8_t* table_ = nullptr;
  char error_[kErrorCapacity] = {};
};

}  // namespace ubd
