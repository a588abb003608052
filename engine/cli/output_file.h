// Outputs that are complete or absent. An OutputFile writes into a temporary file in the
// destination's directory (".<name>.ubd-XXXXXX<ext>") and renames it over the destination on
// commit(); until then an earlier file of that name is untouched, and on failure, destruction or a
// fatal signal the temporary file is removed. A destination that exists and is not a regular file
// (/dev/full, a FIFO) or names an open descriptor (/dev/stdout, /dev/fd/N, also when it is
// redirected to a file) is written directly, and every write error is reported.
#pragma once

#include <string>

namespace ubd::cli {

class OutputFile {
 public:
  OutputFile() = default;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();  // abandons (removes the temporary file) unless committed

  // Creates the temporary file. The temporary name keeps the destination's extension so that
  // encoders choosing the format by name (video writers) can write to temp_path() themselves.
  bool open(const std::string& destination, std::string* error);
  const std::string& temp_path() const { return temp_; }
  const std::string& destination() const { return destination_; }
  // Writes all the bytes (resumed after a signal); false (and error) when the file takes no more.
  bool write(const void* data, std::size_t size, std::string* error);
  // Closes and renames into place; false with `error` when any write failed.
  bool commit(std::string* error);
  // Closes and removes the temporary file.
  void abandon();
  bool is_open() const { return fd_ >= 0 || !temp_.empty(); }
  // Closes the descriptor but keeps the temporary file for an external writer (e.g. a video encoder
  // that opens temp_path() itself); commit() then renames it.
  void release_stream();

 private:
  void close_descriptor();

  std::string destination_;
  std::string temp_;  // empty when writing the destination directly
  int fd_ = -1;
  bool direct_ = false;
  bool failed_ = false;
};

// Writes `content` to `path` through an OutputFile.
bool write_file_atomically(const std::string& path, const std::string& content, std::string* error);

// SIGINT / SIGTERM handling for long runs: the first signal sets interrupted() (the command
// finishes the current frame, closes its outputs and exits 128 + signal); a second one removes
// every uncommitted temporary file and exits at once. SIGPIPE and SIGXFSZ are ignored, so that a
// write to a closed pipe or past the file-size limit fails and is reported like a full disk.
void install_interrupt_handlers();
bool interrupted();
int interrupt_signal();  // the signal number, 0 when none

// Whether a file can be made in folder `dir` now (a file is made and removed again): a folder
// that refuses files (read-only, or a kernel file system such as /proc) is then reported once,
// before a run, instead of once per output. `error` says why not.
bool can_create_files_in(const std::string& dir, std::string* error);

// The folder part of a path: "." for a bare name, "/" for a name in the root.
std::string parent_of(const std::string& path);

// What a destination path names now (following links): nothing, a regular file, or something an
// OutputFile must write in place or refuse. kind_name() words it for an error line.
enum class DestinationKind { kAbsent, kRegular, kDirectory, kPipe, kSocket, kDevice };
DestinationKind destination_kind(const std::string& path);
const char* kind_name(DestinationKind kind);

// Same file (device and inode) as an existing path; false when either does not exist.
bool same_file(const std::string& a, const std::string& b);

}  // namespace ubd::cli
