#include "engine/cli/worker_threads.h"

namespace ubd {
namespace {
// Checks of the round counter before a worker sleeps: about 0.1-0.3 ms, longer than the gaps
// between one frame's rounds, far shorter than the gap between frames.
constexpr int kSpinChecks = 4000;
}  // namespace

WorkerThreads::WorkerThreads(int threads) {
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { worker_loop(); });
}

WorkerThreads::~WorkerThreads() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerThreads::parallel_for(void* self, int task_count, WorkerTask task, void* task_context) {
  static_cast<WorkerThreads*>(self)->run(task_count, task, task_context);
}

void WorkerThreads::take_tasks(WorkerTask task, void* context, int count) {
  for (int i = next_.fetch_add(1); i < count; i = next_.fetch_add(1)) {
    task(context, i);
    finished_.fetch_add(1, std::memory_order_release);
  }
}

void WorkerThreads::run(int task_count, WorkerTask task, void* task_context) {
  if (task_count <= 0) return;
  bool wake_sleepers;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    // A worker that joined the last round late (after its tasks were done) may still take an
    // index: it must have left before next_ restarts at 0 for this round.
    while (busy_.load() != 0) {
      lock.unlock();
      std::this_thread::yield();
      lock.lock();
    }
    task_ = task;
    context_ = task_context;
    count_ = task_count;
    next_.store(0);
    finished_.store(0);
    generation_.fetch_add(1, std::memory_order_release);
    wake_sleepers = sleepers_ > 0;
  }
  if (wake_sleepers) wake_.notify_all();
  take_tasks(task, task_context, task_count);
  // Every task has returned (and its writes are visible here); a worker joining this round from
  // now on finds no index left and never calls the task with the (caller's, dying) context.
  while (finished_.load(std::memory_order_acquire) < task_count) std::this_thread::yield();
}

void WorkerThreads::worker_loop() {
  unsigned seen = 0;
  for (;;) {
    for (int i = 0; i < kSpinChecks && generation_.load(std::memory_order_acquire) == seen; ++i)
      std::this_thread::yield();
    WorkerTask task;
    void* context;
    int count;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if (generation_.load() == seen && !stop_) {
        ++sleepers_;
        wake_.wait(lock, [&] { return stop_ || generation_.load() != seen; });
        --sleepers_;
      }
      if (stop_) return;
      seen = generation_.load();
      // Joined under the lock: a round's parameters are written under it, and only once the
      // workers of the round before have left, so the ones read here are this round's.
      busy_.fetch_add(1);
      task = task_;
      context = context_;
      count = count_;
    }
    take_tasks(task, context, count);
    busy_.fetch_sub(1, std::memory_order_release);
  }
}

}  // namespace ubd
