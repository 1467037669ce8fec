#pragma once
/// \file particle_json.h
/// One particle's analysis as the JSON object `grainshape info` and `grainshape characterise` write for it
/// (every key and its order: docs/cli.md), so that the CLI, the Python bindings and sample runs all give
/// the same document for the same particle.

#include <grainshape/analysis/analyse_particle.h>
#include <grainshape/core/checks.h>

#include <string>
#include <vector>

namespace grainshape {

/// The particle's JSON object, compact (no whitespace; invalid UTF-8 in names becomes U+FFFD): "source",
/// "name", the checks, then the mass properties, hull and form keys, "curvature" and "roundness",
/// "roughness" (or "from_vertices" and "skipped" for a surface that bounds no solid, or "form_error"),
/// "repair", and "error" when the particle failed — `error_message` when given, else ParticleAnalysis::error.
/// `options` are those the analysis ran with (they say whether roughness was requested, and its λc).
std::string particle_json(const ParticleAnalysis& analysis, const ParticleAnalysisOptions& options,
                          const std::string& error_message = {});

/// Why a checked mesh is not a valid solid, one short phrase each ("open: 4 boundary edges", ...);
/// empty when check.is_valid_solid().
std::vector<std::string> solid_problems(const MeshCheck& check);

} // namespace grainshape
