#pragma once
/// \file ordered_parallel.h
/// The ordered parallel pipeline under every run over many particles (analyse_sample.h, and the CLI's
/// clump, export and fidelity runs): items are produced one at a time in input order, processed on
/// `jobs` threads, and handed on one at a time in input order as soon as an item and every item before it
/// are done. So a caller can write one row per item as it finishes (a JSONL log, a progress bar) and
/// drop the item, the rows are the same, byte for byte, for every number of jobs, and at most 2·jobs
/// items are alive at once (memory stays bounded however long the run). TBB's parallel_pipeline with a
/// serial-in-order first and last stage (docs/cli.md, "Runs over many particles").

#include <functional>
#include <memory>
#include <optional>
#include <utility>

namespace grainshape {

/// The type-erased core of run_in_order: `next` returns a new item (or nullptr at the end), `work`
/// processes one (concurrently with others), `deliver` takes ownership of one (serially, in order).
/// Use run_in_order.
void run_in_order_erased(int jobs, const std::function<void*()>& next, const std::function<void(void*)>& work,
                         const std::function<void(void*)>& deliver, void (*destroy)(void*));

/// Calls next() until it returns std::nullopt (serially, in the caller's order), work(item) for each item
/// on up to `jobs` threads (0 = every core, TBB's default concurrency; 1 = serial, in the caller's thread,
/// no pool), and deliver(std::move(item)) for each item in the order next() made them, one call at a time.
/// next and deliver never run concurrently with themselves; work runs concurrently with everything, on
/// different items. An exception thrown by any of the three stops the run and propagates (items in
/// flight are destroyed); `work` should catch what belongs to one item and record it in the item.
template <class Item>
void run_in_order(int jobs, const std::function<std::optional<Item>()>& next, const std::function<void(Item&)>& work,
                  const std::function<void(Item&&)>& deliver) {
  run_in_order_erased(
      jobs,
      [&]() -> void* {
        std::optional<Item> item = next();
        return item ? new Item(std::move(*item)) : nullptr;
      },
      [&](void* p) { work(*static_cast<Item*>(p)); },
      [&](void* p) {
        std::unique_ptr<Item> owned(static_cast<Item*>(p));
        deliver(std::move(*owned));
      },
      [](void* p) { delete static_cast<Item*>(p); });
}

} // namespace grainshape
