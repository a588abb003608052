// Turns a model blob into C source that defines it as a const, 64-byte-aligned byte array,
// so firmware without a file system links the model and the engine uses it in place:
//   extern const unsigned char NAME[];  extern const unsigned long NAME_size;
//   DetectorModel m; m.open(NAME, NAME_size);
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ubd {

// True when `name` is a usable C identifier.
bool is_c_identifier(const std::string& name);

// The C source text (C99 and C++ compatible). `origin` is mentioned in the header comment.
std::string blob_to_c_source(const std::vector<std::uint8_t>& blob, const std::string& name, const std::string& origin);

}  // namespace ubd
