// Sub-command registry of the `ubd` front end. A command file registers itself:
//   UBD_COMMAND(detect, "detect people in images, directories, videos or camera:N", run_detect);
// so runtime (engine/cli) and offline (models/cli) commands live in their own files.
#pragma once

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

}  // namespace ubd::cli

#define UBD_COMMAND(name, summary, fn) \
  static const int ubd_command_registered_##name = ::ubd::cli::register_command(#name, summary, fn)
