// Whole-file input, the reading twin of output_file.h: one place that says why a file could not
// be read (missing, unreadable, a directory, a read error) in a line that names it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace ubd::cli {

constexpr std::size_t kWholeFile = std::numeric_limits<std::size_t>::max();

// Reads the file at `path` into `bytes`, at most `limit` bytes: a caller that refuses larger
// files passes its limit + 1 and compares the size, so that a huge file is never read whole.
// False with `error` = "cannot read [what ]PATH: REASON" when it cannot; `what` ("model",
// "member blob") says which of a command's inputs it is.
bool read_whole_file(const std::string& path, std::vector<std::uint8_t>* bytes, std::string* error,
                     const std::string& what = "", std::size_t limit = kWholeFile);
bool read_whole_file(const std::string& path, std::string* text, std::string* error, const std::string& what = "",
                     std::size_t limit = kWholeFile);

}  // namespace ubd::cli
