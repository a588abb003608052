// Sub-command registry and dispatch shared by the runtime command (`ubd`, engine/cli/main.cpp)
// and the offline one (`ubd-offline`, models/cli/main.cpp).
#include "engine/cli/command.h"

#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>

namespace ubd::cli {
namespace {
constexpr int kMaxCommands = 32;
Command g_commands[kMaxCommands];
int g_count = 0;

void print_usage(const char* program) {
  std::printf("usage: %s <command> [options]\n\ncommands:\n", program);
  for (int i = 0; i < command_count(); ++i) {
    const auto& c = command_at(i);
    std::printf("  %-16s %s\n", c.name, c.summary);
  }
  std::printf("\n`%s <command> --help` describes a command.\n", program);
}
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

int command_main(const char* program, const char* other_hint, int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    print_usage(program);
    return argc < 2 ? 2 : 0;
  }
  const Command* cmd = find_command(argv[1]);
  if (cmd == nullptr) {
    std::fprintf(stderr, "%s: unknown command '%s'%s\n", program, argv[1], other_hint);
    return 2;
  }
  // The boundary: whatever a command did not catch becomes one line and exit status 2.
  try {
    return cmd->run(argc - 1, argv + 1);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s %s: out of memory\n", program, argv[1]);
  } catch (const std::exception& e) {
    std::string what = e.what();
    for (char& c : what)
      if (c == '\n' || c == '\r') c = ' ';
    std::fprintf(stderr, "%s %s: %s\n", program, argv[1], what.c_str());
  } catch (...) {
    std::fprintf(stderr, "%s %s: unexpected error\n", program, argv[1]);
  }
  return 2;
}

int run_guarded(const char* label, CommandFn run, int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: out of memory\n", label);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", label, one_line(e.what()).c_str());
  }
  return 2;
}

std::string one_line(const char* what) {
  std::string s = what;
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

}  // namespace ubd::cli
