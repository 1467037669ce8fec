#include "grainshape/analysis/analyse_sample.h"

#include <oneapi/tbb/parallel_pipeline.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <utility>

namespace grainshape {

void analyse_sample(std::vector<Particle>& particles, const ParticleAnalysisOptions& analysis,
                    const SampleRunOptions& options,
                    const std::function<void(std::size_t, std::vector<ParticleAnalysis>&&)>& deliver) {
  const int jobs = options.jobs > 0 ? options.jobs : tbb::this_task_arena::max_concurrency();
  struct Item {
    std::size_t index = 0;
    std::vector<ParticleAnalysis> results;
  };
  std::size_t next = 0;
  const std::size_t n = particles.size();
  // One particle's results; its mesh is released once it has been analysed.
  auto analyse = [&](std::size_t i) {
    std::vector<ParticleAnalysis> results;
    if (options.repair)
      results = analyse_repaired(particles[i], analysis, options.repair_options);
    else
      results.push_back(analyse_particle(particles[i], analysis));
    particles[i].mesh = Mesh{};
    return results;
  };
  auto run = [&] {
    // Input and output stages are serial and in order; the analyses run in parallel in between. At most
    // 2·jobs particles are in flight, so results wait for a slow predecessor without piling up.
    tbb::parallel_pipeline(
        static_cast<std::size_t>(std::max(2, 2 * jobs)),
        tbb::make_filter<void, Item*>(tbb::filter_mode::serial_in_order,
                                      [&](tbb::flow_control& fc) -> Item* {
                                        while (next < n && options.skip && options.skip(next)) {
                                          particles[next].mesh = Mesh{};
                                          ++next;
                                        }
                                        if (next >= n) {
                                          fc.stop();
                                          return nullptr;
                                        }
                                        Item* item = new Item;
                                        item->index = next++;
                                        return item;
                                      }) &
            tbb::make_filter<Item*, Item*>(tbb::filter_mode::parallel,
                                           [&](Item* item) {
                                             item->results = analyse(item->index);
                                             return item;
                                           }) &
            tbb::make_filter<Item*, void>(tbb::filter_mode::serial_in_order, [&](Item* item) {
              std::unique_ptr<Item> owned(item);
              deliver(owned->index, std::move(owned->results));
            }));
  };
  if (jobs == 1) {
    // Serial: the same stages in the caller's thread, no pool.
    for (std::size_t i = 0; i < n; ++i) {
      if (options.skip && options.skip(i)) {
        particles[i].mesh = Mesh{};
        continue;
      }
      deliver(i, analyse(i));
    }
    return;
  }
  tbb::task_arena arena(jobs);
  arena.execute(run);
}

std::string geometry_hash(const Mesh& mesh) {
  std::uint64_t h = 14695981039346656037ull;
  auto add = [&h](const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) {
      h ^= p[i];
      h *= 1099511628211ull;
    }
  };
  const std::int64_t sizes[2] = {static_cast<std::int64_t>(mesh.V.rows()), static_cast<std::int64_t>(mesh.F.rows())};
  add(sizes, sizeof sizes);
  add(mesh.V.data(), static_cast<std::size_t>(mesh.V.size()) * sizeof(double));
  add(mesh.F.data(), static_cast<std::size_t>(mesh.F.size()) * sizeof(int));
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

} // namespace grainshape
