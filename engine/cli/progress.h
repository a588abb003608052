// Progress bar with rate and ETA on stderr, for the offline tools' long steps.
// Thread-safe: worker threads call tick(); redraws are throttled to ~10 per second.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>

namespace ubd {

class Progress {
 public:
  Progress(std::string label, std::size_t total);
  ~Progress();  // finishes the line if done() was not called

  void tick(std::size_t n = 1);
  void done();

 private:
  void draw(std::size_t count, bool final_line);

  std::string label_;
  std::size_t total_;
  std::atomic<std::size_t> count_{0};
  std::int64_t start_ns_;
  std::int64_t last_draw_ns_ = 0;
  bool finished_ = false;
  bool is_tty_;
  std::mutex mutex_;
};

}  // namespace ubd
