// `ubd blob-to-c BLOB OUT.c NAME`: the blob as a const, 64-byte-aligned C array for firmware.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "engine/blob/blob_reader.h"
#include "engine/cli/blob_c_array.h"
#include "engine/cli/command.h"
#include "engine/cli/frame_source.h"
#include "engine/cli/input_file.h"
#include "engine/cli/output_file.h"

namespace {

// Largest blob embedded (the shipped ones are 0.1-2 MB): a C file of ~6 bytes per blob byte.
constexpr std::size_t kMaxBlobBytes = std::size_t(256) << 20;

int run_blob_to_c_checked(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(argc == 2 && std::strcmp(argv[1], "--help") == 0 ? stdout : stderr,
                 "usage: ubd blob-to-c BLOB OUT.c NAME\n"
                 "  writes OUT.c defining `const unsigned char NAME[]` (64-byte aligned) and\n"
                 "  `const unsigned long NAME_size`, for linking a model into firmware.\n"
                 "  OUT.c is written to a temporary file and renamed when complete.\n"
                 "  Exit status: 0 written, 1 the blob is not valid, 2 usage or I/O error.\n");
    return argc == 2 && std::strcmp(argv[1], "--help") == 0 ? 0 : 2;
  }
  const std::string in_path = argv[1], out_path = argv[2], name = argv[3];
  if (!ubd::is_c_identifier(name)) {
    std::fprintf(stderr, "ubd blob-to-c: '%s' is not a C identifier\n", name.c_str());
    return 2;
  }
  if (!ubd::cli::is_regular_file(in_path)) {
    std::fprintf(stderr, "ubd blob-to-c: %s is not a regular file\n", in_path.c_str());
    return 2;
  }
  if (ubd::cli::same_file(in_path, out_path)) {
    std::fprintf(stderr, "ubd blob-to-c: OUT.c %s is the blob itself; refusing to write over it\n", out_path.c_str());
    return 2;
  }
  std::vector<std::uint8_t> blob;
  std::string read_error;
  if (!ubd::cli::read_whole_file(in_path, &blob, &read_error, "", kMaxBlobBytes + 1)) {
    std::fprintf(stderr, "ubd blob-to-c: %s\n", read_error.c_str());
    return 2;
  }
  if (blob.size() > kMaxBlobBytes) {
    std::fprintf(stderr, "ubd blob-to-c: %s: larger than 256 MB, not a model blob\n", in_path.c_str());
    return 2;
  }
  // Refuse to embed something the engine would reject later, on the robot.
  std::vector<std::uint64_t> aligned((blob.size() + 7) / 8);
  if (!blob.empty()) std::memcpy(aligned.data(), blob.data(), blob.size());
  ubd::BlobReader reader;
  if (reader.open(aligned.data(), blob.size(), 0) != ubd::Status::kOk) {
    std::fprintf(stderr, "ubd blob-to-c: %s is not a valid blob: %s\n", in_path.c_str(), reader.error());
    return 1;
  }
  const std::string source = ubd::blob_to_c_source(blob, name, in_path);
  std::string error;
  if (!ubd::cli::write_file_atomically(out_path, source, &error)) {
    std::fprintf(stderr, "ubd blob-to-c: %s\n", error.c_str());
    return 2;
  }
  std::printf("%s: %zu bytes (model kind %u) -> %s as %s[]\n", in_path.c_str(), blob.size(), reader.model_kind(),
              out_path.c_str(), name.c_str());
  return 0;
}

int run_blob_to_c(int argc, char** argv) {
  return ubd::cli::run_guarded("ubd blob-to-c", run_blob_to_c_checked, argc, argv);
}

}  // namespace

// Registered by hand: the command name has a hyphen, which UBD_COMMAND's identifier cannot.
static const int registered_blob_to_c = ubd::cli::register_command(
    "blob-to-c", "embed a model blob in firmware as a const, 64-byte-aligned C array", run_blob_to_c);
