#include "engine/cli/option_reader.h"

#include <cstdio>
#include <cstdlib>

namespace ubd::cli {

bool OptionReader::next() {
  if (at_ + 1 >= argc_) return false;
  option_ = argv_[++at_];
  return true;
}

const char* OptionReader::value() {
  if (at_ + 1 >= argc_) {
    std::fprintf(stderr, "%s: %s needs a value\n%s", command_, option_.c_str(), usage_ != nullptr ? usage_ : "");
    std::exit(2);
  }
  return argv_[++at_];
}

void OptionReader::refuse(const std::string& message) const {
  std::fprintf(stderr, "%s: %s\n", command_, message.c_str());
  std::exit(2);
}

}  // namespace ubd::cli
