// `ubd` — entry point: dispatches to the registered sub-commands.
#include <cstdio>
#include <cstring>

#include "engine/cli/command.h"

namespace ubd::cli {
namespace {
constexpr int kMaxCommands = 32;
Command g_commands[kMaxCommands];
int g_count = 0;
}  // namespace

int register_command(const char* name, const char* summary, CommandFn run) {
  if (g_count < kMaxCommands) g_commands[g_count++] = Command{name, summary, run};
  return g_count;
}

const Command* find_command(const char* name) {
  for (int i = 0; i < g_count; ++i)
    if (std::strcmp(g_commands[i].name, name) == 0) return &g_commands[i];
  return nullptr;
}

int command_count() { return g_count; }
const Command& command_at(int i) { return g_commands[i]; }

}  // namespace ubd::cli

namespace {
void print_usage() {
  std::printf("usage: ubd <command> [options]\n\ncommands:\n");
  for (int i = 0; i < ubd::cli::command_count(); ++i) {
    const auto& c = ubd::cli::command_at(i);
    std::printf("  %-16s %s\n", c.name, c.summary);
  }
  std::printf("\n`ubd <command> --help` describes a command.\n");
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    print_usage();
    return argc < 2 ? 2 : 0;
  }
  const ubd::cli::Command* cmd = ubd::cli::find_command(argv[1]);
  if (cmd == nullptr) {
    std::fprintf(stderr, "ubd: unknown command '%s'\n", argv[1]);
    print_usage();
    return 2;
  }
  return cmd->run(argc - 1, argv + 1);
}
