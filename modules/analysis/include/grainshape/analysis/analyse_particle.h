#pragma once
/// \file analyse_particle.h
/// The characterisation of one particle in one call — what `grainshape info` and `grainshape characterise`
/// run for each particle: the topology checks, the mass properties and convex hull of the solid, and
/// (with ParticleAnalysisOptions::form) the form (characterise.h), the curvature, Wadell/Wentworth
/// roundness and the Kong–Fonseca and Harkness–Zervos angularities (roundness module) and the surface
/// roughness (roughness module). Every shared piece is computed once and handed on: one check_mesh, one
/// hull and one set of mass properties for the form methods, characterise's inscribed sphere for the
/// roundness, its fitted ellipsoid for the Harkness–Zervos angularity when it has the one asked for.
///
/// What is computed for which surface (docs/form.md, "Surfaces that bound no solid as given"):
/// - a closed, consistently oriented surface with a positive enclosed volume: everything;
/// - the same wound inward: the solid it encloses (faces reversed, ParticleAnalysis::reoriented) unless
///   `strict`, which keeps its negative volume and gives it no form;
/// - any other surface with valid coordinates and indices: the form of its vertices and faces only
///   (FormReport::from_vertices; curvature yes, roundness, angularity and roughness skipped), unless
///   `strict`.
/// One particle's failure never throws: it is ParticleAnalysis::error, with everything computed before it.

#include <grainshape/core/checks.h>
#include <grainshape/core/convex_hull.h>
#include <grainshape/core/mass_properties.h>
#include <grainshape/core/mesh.h>
#include <grainshape/core/repair.h>
#include <grainshape/form/characterise.h>
#include <grainshape/roughness/particle_roughness.h>
#include <grainshape/roundness/angularity.h>
#include <grainshape/roundness/curvature.h>
#include <grainshape/roundness/roundness.h>

#include <optional>
#include <string>
#include <vector>

namespace grainshape {

/// Curvature, roundness and angularity of a characterised particle.
struct RoundnessAnalysisOptions {
  bool enabled = true;
  CurvatureOptions curvature;       ///< estimator (jet or Meyer) and its neighbourhood
  /// Corner tolerance and minimum corner size; R_in is always the form's inscribed sphere (so its
  /// `inscribed_radius` and `inscribed` are ignored).
  RoundnessOptions roundness;
  HarknessZervosOptions angularity; ///< the ellipsoid (inertia by default) and its meshing; `fitted` is ignored
};

struct ParticleAnalysisOptions {
  CheckOptions check;         ///< the topology checks (self-intersections on by default)
  MassPropertiesOptions mass; ///< arithmetic and density (also those of the form)
  /// Refuse what a user would otherwise get with a note: an inward surface keeps its negative volume
  /// and gets no form; a surface that bounds no solid gets no form from its vertices.
  bool strict = false;
  /// The form: absent = checks, mass properties and hull only (`grainshape info`). Its `mass`,
  /// `reorient_inward` and `from_vertices` are set from `mass` and `strict`.
  std::optional<CharacteriseOptions> form;
  RoundnessAnalysisOptions roundness; ///< with `form`
  /// Area-weighted patch roughness (particle_roughness) of characterised solids; absent = none.
  std::optional<roughness::ParticleRoughnessOptions> roughness;
  bool keep_surface = false; ///< keep the analysed surface in ParticleAnalysis::surface
};

/// Curvature, roundness and angularity of one particle (ParticleAnalysis::roundness).
struct RoundnessAnalysis {
  MethodResult<Curvature> curvature;
  CurvatureSummary summary; ///< of `curvature`, when it succeeded
  /// Non-empty when roundness was not computed, and why (the surface bounds no solid; the inscribed
  /// sphere was not requested). Then `roundness` is empty.
  std::string skipped;
  /// Absent when the curvature failed or `skipped`; an error when the inscribed sphere failed.
  std::optional<MethodResult<Roundness>> roundness;
  double angularity_kong_fonseca = 0; ///< when `roundness` succeeded (dimensionless)
  /// Needs the enclosed solid: absent when the curvature failed or the form is from the vertices.
  std::optional<MethodResult<HarknessZervosAngularity>> harkness_zervos;
};

struct ParticleAnalysis {
  std::string source, name;           ///< of the particle (a repaired component: "... component k")
  std::optional<MeshCheck> check;     ///< absent only when the check itself failed
  std::optional<RepairReport> repair; ///< analyse_repaired: the report of the particle it came from
  /// A closed surface wound inward was measured as the solid it encloses (faces reversed).
  bool reoriented = false;
  std::optional<MassProperties> mass; ///< of the solid (absent when the surface bounds none)
  std::optional<ConvexHull> hull;     ///< with `mass`, or the form's hull of the vertices
  std::optional<FormReport> form;     ///< when options.form and the particle was characterised
  /// The form of a surface that bounds no solid could not be computed (e.g. coplanar vertices): not an
  /// error of the particle (it has no form), but the reason.
  std::string form_error;
  std::optional<RoundnessAnalysis> roundness;                      ///< with `form`, when enabled
  std::optional<MethodResult<roughness::ParticleRoughness>> roughness; ///< solids with options.roughness
  /// The surface analysed (isolated vertices dropped, faces reversed when `reoriented`), with keep_surface.
  Mesh surface;
  /// Non-empty: the particle failed here (the exception's message); the fields above hold what was computed.
  std::string error;

  [[nodiscard]] bool ok() const { return error.empty(); }
  /// "source [name]", or the source alone when the particle has no name.
  [[nodiscard]] std::string label() const;
};

/// Analyse one particle (see the file comment). Never throws for the particle's own problems: they
/// are in the result's `error`.
ParticleAnalysis analyse_particle(const Particle& particle, const ParticleAnalysisOptions& options);

/// Repair the particle (repair.h), then analyse each component as a particle named
/// "<name> component k" when there are several; every result carries the repair report. When repair
/// fails or leaves nothing, one result with the unrepaired surface's check and the error.
std::vector<ParticleAnalysis> analyse_repaired(const Particle& particle, const ParticleAnalysisOptions& options,
                                               const RepairOptions& repair_options = {});

} // namespace grainshape
