// A command's walk over its arguments: the option at hand and, for an option that takes one,
// the value after it. Every command refuses a missing value the same way, as a usage error:
// "<command>: <option> needs a value" on stderr, then the command's usage text where it gives
// one, and exit status 2 (nothing has run yet while options are read, so exiting is clean).
#pragma once

#include <string>

namespace ubd::cli {

class OptionReader {
 public:
  // `command` starts the message ("ubd detect", "train-detector"); `usage` (may be null) follows it.
  OptionReader(const char* command, int argc, char** argv, const char* usage = nullptr)
      : command_(command), usage_(usage), argc_(argc), argv_(argv) {}

  // Steps to the next argument; false after the last.
  bool next();
  const std::string& option() const { return option_; }
  bool is(const char* name) const { return option_ == name; }
  // The argument after the current option, taken; the usage error above when there is none.
  const char* value();
  const char* command() const { return command_; }
  // Any other usage error: "<command>: <message>" on stderr and exit status 2.
  [[noreturn]] void refuse(const std::string& message) const;

 private:
  const char* command_;
  const char* usage_;
  int argc_;
  char** argv_;
  int at_ = 0;  // argv index of the current option
  std::string option_;
};

}  // namespace ubd::cli
