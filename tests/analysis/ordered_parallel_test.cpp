// run_in_order (grainshape/analysis/ordered_parallel.h): every item delivered once, in the order made,
// for any number of jobs; at most 2·jobs items alive; exceptions propagate.
#include <grainshape/analysis/ordered_parallel.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace {

struct Item {
  std::size_t index = 0;
  double value = 0;
};

// A result that depends only on the item, with a cost that varies a lot between items (so that later
// items finish before earlier ones when several run at once).
double slow_value(std::size_t i) {
  double x = 0;
  const std::size_t n = 2000 + (i * 7919) % 40000;
  for (std::size_t k = 0; k < n; ++k) x += 1.0 / static_cast<double>((k + 1) * (i + 1));
  return x;
}

std::vector<std::pair<std::size_t, double>> run(int jobs, std::size_t n, std::size_t* max_alive = nullptr,
                                                std::set<std::thread::id>* threads = nullptr) {
  std::vector<std::pair<std::size_t, double>> out;
  std::size_t next = 0, made = 0;
  std::atomic<std::size_t> delivered{0};
  std::mutex m;
  grainshape::run_in_order<Item>(
      jobs,
      [&]() -> std::optional<Item> {
        if (next >= n) return std::nullopt;
        ++made;
        if (max_alive) *max_alive = std::max(*max_alive, made - delivered.load());
        return Item{next++, 0};
      },
      [&](Item& it) {
        it.value = slow_value(it.index);
        if (threads) {
          const std::lock_guard<std::mutex> lock(m);
          threads->insert(std::this_thread::get_id());
        }
      },
      [&](Item&& it) {
        out.emplace_back(it.index, it.value);
        ++delivered;
      });
  return out;
}

} // namespace

TEST_CASE("run_in_order delivers every item once, in order, the same for every number of jobs",
          "[analysis][ordered_parallel]") {
  const std::size_t n = 200;
  const auto serial = run(1, n);
  REQUIRE(serial.size() == n);
  for (std::size_t i = 0; i < n; ++i) {
    REQUIRE(serial[i].first == i);
    REQUIRE(serial[i].second == slow_value(i)); // the same function, computed independently here
  }
  for (int jobs : {2, 3, 8}) {
    std::size_t max_alive = 0;
    const auto parallel = run(jobs, n, &max_alive);
    REQUIRE(parallel == serial);
    // TBB's pipeline runs at most 2·jobs tokens: items made and not yet delivered.
    CHECK(max_alive <= static_cast<std::size_t>(2 * jobs));
    CHECK(max_alive >= 1);
  }
  CHECK(run(0, 0).empty());
  CHECK(run(2, 0).empty());
}

TEST_CASE("run_in_order with one job runs in the caller's thread", "[analysis][ordered_parallel]") {
  std::set<std::thread::id> threads;
  run(1, 20, nullptr, &threads);
  REQUIRE(threads.size() == 1);
  CHECK(*threads.begin() == std::this_thread::get_id());
}

TEST_CASE("run_in_order propagates an exception of any stage", "[analysis][ordered_parallel]") {
  for (int jobs : {1, 2}) {
    for (int stage = 0; stage < 3; ++stage) {
      std::size_t next = 0, delivered = 0;
      auto go = [&] {
        grainshape::run_in_order<Item>(
            jobs,
            [&]() -> std::optional<Item> {
              if (stage == 0 && next == 7) throw std::runtime_error("next");
              if (next >= 50) return std::nullopt;
              return Item{next++, 0};
            },
            [&](Item& it) {
              if (stage == 1 && it.index == 9) throw std::runtime_error("work");
            },
            [&](Item&& it) {
              if (stage == 2 && it.index == 11) throw std::runtime_error("deliver");
              ++delivered;
            });
      };
      REQUIRE_THROWS_AS(go(), std::runtime_error);
      // items after the failing one are never delivered
      CHECK(delivered <= (stage == 0 ? 7u : stage == 1 ? 9u : 11u));
    }
  }
}
