// Finds the default model of `ubd detect` in <exe dir>/models/, where the build copies
// models/shipped/ and `install` puts them (no environment needed): kDefaultModelName when
// present, else the first *.ubm by name whose header says it is a detector or a detector
// bundle (pose blobs live there too).
#pragma once

#include <string>

// The default detector: the one name to change when another shipped model (or bundle)
// becomes the default. A macro as well, so usage texts can splice it in at compile time.
#define UBD_DEFAULT_MODEL_NAME "ubd_default.ubm"

namespace ubd::cli {

constexpr const char* kDefaultModelName = UBD_DEFAULT_MODEL_NAME;

// Directory holding the running executable (from /proc/self/exe), "" if unknown.
std::string executable_dir();
// Path of the default model, or "" with `error` saying where it looked.
std::string default_model_path(std::string* error);

}  // namespace ubd::cli
