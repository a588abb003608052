#include "engine/cli/riff_file.h"

#include <sys/types.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>

namespace ubd::cli {

bool riff_file_is_whole(const std::string& path, std::string* why) {
  const std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) {
    *why = "cannot read it back: " + std::string(std::strerror(errno));
    return false;
  }
  if (fseeko(file.get(), 0, SEEK_END) != 0) {
    *why = "cannot read it back: " + std::string(std::strerror(errno));
    return false;
  }
  const std::uint64_t size = static_cast<std::uint64_t>(ftello(file.get()));
  std::uint64_t at = 0;
  int chunks = 0;
  while (at + 8 <= size) {
    unsigned char head[8];
    if (fseeko(file.get(), static_cast<off_t>(at), SEEK_SET) != 0 || std::fread(head, 1, 8, file.get()) != 8) break;
    if (chunks == 0 && std::memcmp(head, "RIFF", 4) != 0) {
      *why = "it does not start with a RIFF header";
      return false;
    }
    const std::uint64_t length = static_cast<std::uint64_t>(head[4]) | static_cast<std::uint64_t>(head[5]) << 8 |
                                 static_cast<std::uint64_t>(head[6]) << 16 | static_cast<std::uint64_t>(head[7]) << 24;
    at += 8 + length + (length & 1);  // chunks are padded to an even length
    ++chunks;
  }
  if (chunks > 0 && at == size) return true;
  if (at > size)
    *why = "the encoder's writes were cut short (the file has " + std::to_string(size) + " of its " +
           std::to_string(at) + " bytes; disk full or file-size limit?)";
  else
    *why = size == 0 ? std::string("the encoder wrote nothing")
                     : "its last " + std::to_string(size - at) + " bytes belong to no chunk";
  return false;
}

}  // namespace ubd::cli
