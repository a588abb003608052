// The progress bar lives with the runtime command (engine/cli/progress.h); offline tools use the same one.
#pragma once
#include "engine/cli/progress.h"
