// Read-only mapping of a whole file (model blobs are used in place, never copied).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace ubd {

class MappedFile {
 public:
  MappedFile() = default;
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  MappedFile(MappedFile&& other) noexcept;
  MappedFile& operator=(MappedFile&& other) noexcept;

  // Maps `path`; on failure returns false and error() says why.
  bool open(const char* path);
  void close();

  const std::uint8_t* data() const { return data_; }
  std::size_t size() const { return size_; }
  const std::string& error() const { return error_; }

 private:
  const std::uint8_t* data_ = nullptr;
  std::size_t size_ = 0;
  std::string error_;
};

}  // namespace ubd
