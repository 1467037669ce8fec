#include "grainshape/analysis/ordered_parallel.h"

#include <oneapi/tbb/parallel_pipeline.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <cstddef>
#include <mutex>
#include <unordered_set>

namespace grainshape {

void run_in_order_erased(int jobs, const std::function<void*()>& next, const std::function<void(void*)>& work,
                         const std::function<void(void*)>& deliver, void (*destroy)(void*)) {
  if (jobs <= 0) jobs = tbb::this_task_arena::max_concurrency();
  if (jobs == 1) {
    // Serial: the same three stages in the caller's thread, no pool.
    while (void* item = next()) {
      try {
        work(item);
      } catch (...) {
        destroy(item);
        throw;
      }
      deliver(item); // owns the item from here
    }
    return;
  }
  // Items made but not yet delivered, destroyed if an exception stops the pipeline (its tokens are plain
  // pointers, which it would drop).
  std::mutex mutex;
  std::unordered_set<void*> live;
  auto run = [&] {
    // At most 2·jobs items in flight: a result waits for a slow predecessor without piling up.
    tbb::parallel_pipeline(
        static_cast<std::size_t>(std::max(2, 2 * jobs)),
        tbb::make_filter<void, void*>(tbb::filter_mode::serial_in_order, [&](tbb::flow_control& fc) -> void* {
          void* item = next();
          if (!item) {
            fc.stop();
            return nullptr;
          }
          const std::lock_guard<std::mutex> lock(mutex);
          live.insert(item);
          return item;
        }) & tbb::make_filter<void*, void*>(tbb::filter_mode::parallel, [&](void* item) {
          work(item);
          return item;
        }) & tbb::make_filter<void*, void>(tbb::filter_mode::serial_in_order, [&](void* item) {
          {
            const std::lock_guard<std::mutex> lock(mutex);
            live.erase(item);
          }
          deliver(item); // owns the item from here
        }));
  };
  tbb::task_arena arena(jobs);
  try {
    arena.execute(run);
  } catch (...) {
    for (void* item : live) destroy(item);
    throw;
  }
}

} // namespace grainshape
