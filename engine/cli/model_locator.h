// Finds the default model of `ubd detect` in <exe dir>/models/, where the build copies
// models/shipped/ and `install` puts them (no environment needed): default.ubm when present,
// else the first *.ubm by name whose header says it is a detector (pose blobs live there too).
#pragma once

#include <string>

namespace ubd::cli {

// Directory holding the running executable (from /proc/self/exe), "" if unknown.
std::string executable_dir();
// Path of the default model, or "" with `error` saying where it looked.
std::string default_model_path(std::string* error);

}  // namespace ubd::cli
