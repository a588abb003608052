// The blob fuzzers' input: the first byte is a mode, the rest is the blob, copied to 8-byte
// aligned memory (blobs are used in place from aligned memory: mmap, linked arrays). With mode
// bit 0 the container's CRC is recomputed, so that mutations reach the checks behind it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "engine/blob/blob_format.h"
#include "engine/blob/crc32.h"

namespace ubd::fuzz {

// Recomputes the CRC of the container at `blob` (at least a header long).
inline void reseal_crc(std::uint8_t* blob, std::size_t size) {
  const std::uint32_t crc = crc32(blob + blob::kCrcStart, size - blob::kCrcStart);
  std::memcpy(blob + 24, &crc, 4);
}

class FuzzBlob {
 public:
  // `size` >= 1 (the mode byte).
  FuzzBlob(const std::uint8_t* data, std::size_t size) : mode_(data[0]), size_(size - 1), storage_(size_ / 8 + 1) {
    if (size_) std::memcpy(bytes(), data + 1, size_);
    resealed_ = (mode_ & 1) && size_ >= blob::kHeaderBytes;
    if (resealed_) reseal_crc(bytes(), size_);
  }
  std::uint8_t* bytes() { return reinterpret_cast<std::uint8_t*>(storage_.data()); }
  std::size_t size() const { return size_; }
  std::uint8_t mode() const { return mode_; }
  bool resealed() const { return resealed_; }  // mode bit 0 and long enough for a header

 private:
  std::uint8_t mode_;
  std::size_t size_;
  std::vector<std::uint64_t> storage_;
  bool resealed_ = false;
};

}  // namespace ubd::fuzz
