// `ubd-offline` — the offline tools: import-toolbox, train-detector, tighten-cascade, eval-detect, bundle,
// train-pose, eval-pose, sweep-pose. The runtime command `ubd` (detect, classify, blob-to-c) does not link them.
#include "engine/cli/command.h"

int main(int argc, char** argv) {
  return ubd::cli::command_main("ubd-offline", " (detect, classify and blob-to-c are commands of ubd)", argc, argv);
}
