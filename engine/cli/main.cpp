// `ubd` — the runtime command (detect, classify, blob-to-c). It links the engine and OpenCV's
// image and video I/O only; the offline tools (import, train, eval, sweep) are `ubd-offline`.
#include "engine/cli/command.h"

int main(int argc, char** argv) {
  return ubd::cli::command_main("ubd", " (import-toolbox, train-*, eval-* and sweep-* are commands of ubd-offline)",
                                argc, argv);
}
