// Monotonic clock for timing frames and benchmarks.
#pragma once

#include <cstdint>

namespace ubd {

std::int64_t monotonic_ns();
inline double monotonic_ms() { return static_cast<double>(monotonic_ns()) * 1e-6; }

}  // namespace ubd
