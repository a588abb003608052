// A worker pool supplied by the caller: the engine owns no threads, it hands independent work to
// the caller's pool through this hook. C-compatible (the C API, Python and ROS pass the same shape).
//
// CONTRACT for parallel_for(pool_context, task_count, task, task_context):
//   - call task(task_context, i) exactly once for every i in [0, task_count), on any threads,
//     in any order, any number of them at the same time (one thread running all of them in turn
//     is a valid pool);
//   - return only when every call has returned.
// The engine calls it from detect() with task_count <= the maximum given at init (e.g.
// DetectorLimits::max_workers); task i is the engine's lane i, which owns lane i's scratch, so no
// two concurrent tasks share scratch whatever the pool does. Tasks never wait for each other, so
// a pool with fewer threads than tasks cannot deadlock. Tasks do not allocate.
#pragma once

namespace ubd {

using WorkerTask = void (*)(void* task_context, int index);
using ParallelFor = void (*)(void* pool_context, int task_count, WorkerTask task, void* task_context);

struct WorkerPool {
  ParallelFor parallel_for = nullptr;  // null: everything runs on the calling thread
  void* context = nullptr;             // the pool's own state, passed back as pool_context
};

// Runs task(task_context, i) for i in [0, task_count): through the pool when it has a hook and
// there is more than one task, else in turn on the calling thread.
inline void run_tasks(const WorkerPool& pool, int task_count, WorkerTask task, void* task_context) {
  if (pool.parallel_for != nullptr && task_count > 1) {
    pool.parallel_for(pool.context, task_count, task, task_context);
    return;
  }
  for (int i = 0; i < task_count; ++i) task(task_context, i);
}

}  // namespace ubd
