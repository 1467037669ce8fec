#pragma once
/// \file analyse_sample.h
/// Many particles at once: analyse_particle on `jobs` threads, each result handed on in input order as soon
/// as it and every result before it are done — so a caller can write one row per particle as it finishes
/// (JSONL, a progress bar) and drop the particle, and the rows are the same, byte for byte, for every
/// number of jobs. Plus the key that names a particle across runs (resuming a run).

#include <grainshape/analysis/analyse_particle.h>
#include <grainshape/core/mesh.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace grainshape {

struct SampleRunOptions {
  int jobs = 0;        ///< threads; 0 = every core (TBB's default concurrency), 1 = serial
  bool repair = false; ///< analyse_repaired instead of analyse_particle (each component is a result)
  RepairOptions repair_options;
  /// Particles that need no analysis (done in an earlier run): skip(i) == true and `deliver` is not called for i.
  std::function<bool(std::size_t)> skip;
};

/// Analyse particles[i] for every i (not skipped), `options.jobs` at a time, and call
/// deliver(i, results) in increasing i, one call at a time. results holds one analysis (several with
/// `repair`). Each particle's mesh is released (cleared) once it has been analysed, so memory falls as
/// the run goes. Exceptions thrown by `deliver` stop the run and propagate; the analyses themselves never
/// throw (ParticleAnalysis::error).
void analyse_sample(std::vector<Particle>& particles, const ParticleAnalysisOptions& analysis,
                    const SampleRunOptions& options,
                    const std::function<void(std::size_t, std::vector<ParticleAnalysis>&&)>& deliver);

/// A 64-bit FNV-1a hash of the mesh's vertex and face arrays (their sizes, the exact bits of every
/// coordinate and index): equal for the same geometry read the same way, different (with overwhelming
/// probability) after any change. As 16 lower-case hex digits.
std::string geometry_hash(const Mesh& mesh);

} // namespace grainshape
