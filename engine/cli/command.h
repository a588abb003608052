// Sub-command registry of the `ubd` front end. A command file registers itself:
//   UBD_COMMAND(detect, "detect people in images, directories, videos or camera:N", run_detect);
// Runtime commands (engine/cli/cmd_*.cpp) make `ubd`; offline ones (models/cli) make `ubd-offline`.
#pragma once

#include <string>

namespace ubd::cli {

using CommandFn = int (*)(int argc, char** argv);  // argv[0] is the sub-command name

struct Command {
  const char* name;
  const char* summary;
  CommandFn run;
};

// Registers at static-initialisation time; returns a dummy so it can initialise a static.
int register_command(const char* name, const char* summary, CommandFn run);
const Command* find_command(const char* name);
int command_count();
const Command& command_at(int i);
// The front end's main(): `program <command> ...`; `other_hint` is appended to the
// unknown-command error (where the other executable's commands are).
int command_main(const char* program, const char* other_hint, int argc, char** argv);

// Runs `run`; an exception that escapes it becomes one line on stderr ("<label>: out of memory"
// or "<label>: <what>") and exit status 2, so that no command ends in std::terminate.
int run_guarded(const char* label, CommandFn run, int argc, char** argv);
// One line from an exception's text (OpenCV's span several): line breaks become spaces,
// trailing spaces go.
std::string one_line(const char* what);

}  // namespace ubd::cli

#define UBD_COMMAND(name, summary, fn) \
  static const int ubd_command_registered_##name = ::ubd::cli::register_command(#name, summary, fn)
