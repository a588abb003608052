// `ubd blob-to-c BLOB OUT.c NAME`: the blob as a const, 64-byte-aligned C array for firmware.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "engine/blob/blob_reader.h"
#include "engine/cli/command.h"
#include "engine/cli/blob_c_array.h"

namespace {

int run_blob_to_c(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr,
                 "usage: ubd blob-to-c BLOB OUT.c NAME\n"
                 "  writes OUT.c defining `const unsigned char NAME[]` (64-byte aligned) and\n"
                 "  `const unsigned long NAME_size`, for linking a model into firmware\n");
    return argc == 2 && std::strcmp(argv[1], "--help") == 0 ? 0 : 2;
  }
  const std::string name = argv[3];
  if (!ubd::is_c_identifier(name)) {
    std::fprintf(stderr, "ubd blob-to-c: '%s' is not a C identifier\n", name.c_str());
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "ubd blob-to-c: cannot read %s\n", argv[1]);
    return 1;
  }
  const std::vector<std::uint8_t> blob((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Refuse to embed something the engine would reject later, on the robot.
  std::vector<std::uint64_t> aligned((blob.size() + 7) / 8);
  if (!blob.empty()) std::memcpy(aligned.data(), blob.data(), blob.size());
  ubd::BlobReader reader;
  if (reader.open(aligned.data(), blob.size(), 0) != ubd::Status::kOk) {
    std::fprintf(stderr, "ubd blob-to-c: %s is not a valid blob: %s\n", argv[1], reader.error());
    return 1;
  }
  const std::string source = ubd::blob_to_c_source(blob, name, argv[1]);
  FILE* f = std::fopen(argv[2], "w");
  const bool ok = f != nullptr && std::fwrite(source.data(), 1, source.size(), f) == source.size();
  const bool closed = f != nullptr && std::fclose(f) == 0;
  if (!ok || !closed) {
    std::fprintf(stderr, "ubd blob-to-c: cannot write %s\n", argv[2]);
    return 1;
  }
  std::printf("%s: %zu bytes (model kind %u) -> %s as %s[]\n", argv[1], blob.size(), reader.model_kind(), argv[2],
              name.c_str());
  return 0;
}

}  // namespace

// Registered by hand: the command name has a hyphen, which UBD_COMMAND's identifier cannot.
static const int registered_blob_to_c = ubd::cli::register_command(
    "blob-to-c", "embed a model blob in firmware as a const, 64-byte-aligned C array", run_blob_to_c);
