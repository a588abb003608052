// A small std::thread pool that implements the engine's worker-pool hook (engine/core/
// worker_pool.h): `ubd detect --threads N` owns one, the engine only calls its hook.
//
// USAGE
//   WorkerThreads threads(2);               // the calling thread and one more
//   detector.set_worker_pool(threads.pool());
// parallel_for() runs the tasks on the pool's threads and on the calling thread, and returns
// when all have finished. One caller at a time (a pool serves one Detector's detect() calls).
// Between rounds the threads spin briefly (the engine's rounds within one frame follow each
// other within microseconds), then sleep until the next round.
#pragma once

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "engine/core/worker_pool.h"

namespace ubd {

class WorkerThreads {
 public:
  // `threads` counts the calling thread: threads - 1 are started (none for 1).
  explicit WorkerThreads(int threads);
  ~WorkerThreads();
  WorkerThreads(const WorkerThreads&) = delete;
  WorkerThreads& operator=(const WorkerThreads&) = delete;

  WorkerPool pool() { return WorkerPool{&WorkerThreads::parallel_for, this}; }
  int threads() const { return static_cast<int>(workers_.size()) + 1; }

 private:
  static void parallel_for(void* self, int task_count, WorkerTask task, void* task_context);
  void run(int task_count, WorkerTask task, void* task_context);
  void worker_loop();
  // Takes task indices of the current round until none is left.
  void take_tasks(WorkerTask task, void* context, int count);

  std::vector<std::thread> workers_;
  std::mutex mutex_;  // guards the round's parameters, sleepers_, stop_
  std::condition_variable wake_;
  WorkerTask task_ = nullptr;
  void* context_ = nullptr;
  int count_ = 0;
  int sleepers_ = 0;
  bool stop_ = false;
  std::atomic<unsigned> generation_{0};  // bumped when a round starts
  std::atomic<int> next_{0};             // next task index of the round
  std::atomic<int> finished_{0};         // tasks of the round that have returned
  std::atomic<int> busy_{0};             // workers inside the round (they may still take an index)
};

}  // namespace ubd
