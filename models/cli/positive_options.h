// The options that say which training positives a detector is made from (--pos, --pos-boxes,
// --rotations, --edge-cut, --seed, ...), read the same way by train-detector and by
// tighten-cascade, which must recompute the positives exactly as the blob was trained.
#pragma once

#include "engine/cli/option_reader.h"
#include "models/trainer/trainer_config.h"

namespace ubd::cli {

// True when the current option of `args` is one of them, its value read into `cfg`; a value
// that does not read is a usage error (OptionReader::refuse: one line, exit status 2).
bool read_positive_option(OptionReader& args, train::TrainerConfig* cfg);

}  // namespace ubd::cli
