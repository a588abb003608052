// Model blob bytes at a 64-byte aligned address (as from mmap), editable: the tests that
// corrupt a blob change a field, reseal the container's CRC and check how the model refuses it.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "engine/blob/blob_format.h"
#include "engine/blob/blob_reader.h"
#include "engine/blob/crc32.h"

namespace ubd::test {

class AlignedBlob {
 public:
  AlignedBlob() = default;
  explicit AlignedBlob(const std::vector<std::uint8_t>& bytes) { assign(bytes); }
  void assign(const std::vector<std::uint8_t>& bytes) {
    storage_.assign(bytes.size() + 64, 0);
    const auto addr = reinterpret_cast<std::uintptr_t>(storage_.data());
    data_ = storage_.data() + ((64 - addr % 64) % 64);
    if (!bytes.empty()) std::memcpy(data_, bytes.data(), bytes.size());
    size_ = bytes.size();
  }
  std::uint8_t* data() { return data_; }
  std::size_t size() const { return size_; }
  // Recomputes the container's CRC after an edit, so that the reader looks past it.
  void reseal() {
    const std::uint32_t crc = crc32(data_ + blob::kCrcStart, size_ - blob::kCrcStart);
    std::memcpy(data_ + 24, &crc, 4);
  }
  // Pointer to the first element of section `id` (through the container's own table), and
  // its element count when `count` is given.
  template <typename T>
  T* section(std::uint32_t id, std::size_t* count = nullptr) {
    BlobReader r;
    EXPECT_EQ(r.open(data_, size_, 0), Status::kOk) << r.error();
    BlobSection s;
    EXPECT_TRUE(r.find(id, &s));
    if (count) *count = static_cast<std::size_t>(s.count);
    return reinterpret_cast<T*>(data_ + (s.data - data_));
  }

 private:
  std::vector<std::uint8_t> storage_;
  std::uint8_t* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace ubd::test
