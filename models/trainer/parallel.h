// Splits [0, n) into one contiguous chunk per thread and runs them concurrently. Chunks are
// a function of (n, threads) only, so results written per index are the same for any run.
#pragma once

#include <cstddef>
#include <functional>

namespace ubd::train {

// fn(begin, end, worker) for worker = 0 .. threads-1; returns when all are done.
void parallel_for(int threads, std::size_t n, const std::function<void(std::size_t, std::size_t, int)>& fn);

// Hardware threads (at least 1).
int default_thread_count();

}  // namespace ubd::train
