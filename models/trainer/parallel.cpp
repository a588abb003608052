#include "models/trainer/parallel.h"

#include <algorithm>
#include <thread>
#include <vector>

namespace ubd::train {

void parallel_for(int threads, std::size_t n, const std::function<void(std::size_t, std::size_t, int)>& fn) {
  const int t = std::max(1, std::min<int>(threads, static_cast<int>(std::max<std::size_t>(n, 1))));
  if (t == 1) {
    fn(0, n, 0);
    return;
  }
  std::vector<std::thread> pool;
  for (int w = 0; w < t; ++w) {
    const std::size_t b = n * static_cast<std::size_t>(w) / static_cast<std::size_t>(t);
    const std::size_t e = n * static_cast<std::size_t>(w + 1) / static_cast<std::size_t>(t);
    pool.emplace_back([&fn, b, e, w] { fn(b, e, w); });
  }
  for (auto& th : pool) th.join();
}

int default_thread_count() { return std::max(1u, std::thread::hardware_concurrency()); }

}  // namespace ubd::train
