#include "grainshape/analysis/analyse_sample.h"

#include "grainshape/analysis/ordered_parallel.h"

#include <cstdio>
#include <optional>
#include <utility>

namespace grainshape {

void analyse_sample(std::vector<Particle>& particles, const ParticleAnalysisOptions& analysis,
                    const SampleRunOptions& options,
                    const std::function<void(std::size_t, std::vector<ParticleAnalysis>&&)>& deliver) {
  struct Item {
    std::size_t index = 0;
    std::vector<ParticleAnalysis> results;
  };
  std::size_t next = 0;
  const std::size_t n = particles.size();
  run_in_order<Item>(
      options.jobs,
      [&]() -> std::optional<Item> {
        while (next < n && options.skip && options.skip(next)) {
          particles[next].mesh = Mesh{};
          ++next;
        }
        if (next >= n) return std::nullopt;
        return Item{next++, {}};
      },
      [&](Item& item) {
        // One particle's results; its mesh is released once it has been analysed.
        Particle& p = particles[item.index];
        if (options.repair) item.results = analyse_repaired(p, analysis, options.repair_options);
        else item.results.push_back(analyse_particle(p, analysis));
        p.mesh = Mesh{};
      },
      [&](Item&& item) { deliver(item.index, std::move(item.results)); });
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
