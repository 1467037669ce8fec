#pragma once
/// \file optimised_clump.h
/// grainshape's own generator: two kinds of start — greedy maximal-coverage choice among medial (locally
/// maximal) inscribed spheres, and k-means clusters of the particle's voxels (one sphere of the cluster's
/// volume at each cluster centroid) — each improved by coordinate descent of every centre and radius on
/// an objective of symmetric-difference volume, volume error, principal-moment error (the clump's inertia
/// about its own centroid) and centroid offset; the best start wins. Spheres may
/// protrude where that balances missing volume or inertia (a thin flake needs it: ten greedy inscribed
/// spheres hold 12% of stone_flake_1's volume).
/// Medial spheres as candidates follow Hubbard 1996 ("Approximating polyhedra with spheres for
/// time-critical collision detection", ACM TOG 15(3)) and Bradshaw & O'Sullivan 2004 ("Adaptive
/// medial-axis approximation for sphere-tree construction", ACM TOG 23(1)); the greedy choice is the
/// classic set-cover heuristic; k-means is Lloyd 1982 (IEEE Trans. Inf. Theory 28(2)) seeded by
/// k-means++ (Arthur & Vassilvitskii 2007, SODA); the descent and objective are our own (docs/clump.md).
#include "grainshape/clump/clump.h"
#include "grainshape/core/mesh.h"

#include <cstdint>
#include <vector>

namespace grainshape {

/// Weights of the descent's objective (dimensionless; each term is dimensionless, docs/clump.md):
///   symmetric_difference · (V_out + V_unc)/V + outside · V_out/V + uncovered · V_unc/V
///   + volume · e_V + moments · e_I + centroid · |x̄_c − x̄|/r_g
///   + mass_penalty · (max(0, e_V − τ_V) + max(0, e_I − τ_I)),
/// e_V = |V_c − V|/V, e_I = max_i |I_c,i − I_i|/I_i (principal moments about each body's own centroid),
/// V_out the clump outside the particle (protrusion), V_unc the particle not covered, r_g the particle's
/// radius of gyration, all counted on the sample voxels. These weights drive the surface refinement (its
/// last stage; earlier stages scale the surface terms by OptimisedClumpOptions::refinement_continuation); there
/// τ_V and τ_I are the larger of mass_tolerance and the mass-first clump's own e_V and e_I, so the surface
/// fit (30 times the mass terms by default) cannot buy a volume or moment error beyond what the mass-first
/// objective reached (or mass_tolerance). `outside`/`uncovered` weigh one side of the surface error more.
struct ClumpObjectiveWeights {
  double symmetric_difference = 30;
  double outside = 0;
  double uncovered = 0;
  double volume = 1;
  double moments = 1;
  double centroid = 1;
  double mass_penalty = 100;
  double mass_tolerance = 0.0075;
};

/// The generator's options. The starts and their descent use the mass-first objective {1, 0, 0, 1, 1, 1, 0, 0}; then (surface_refinement, default) the clump is descended again on the fine grid with
/// `weights`. `surface_refinement = false` is the generator before the surface-fit options (with
/// surface_start false, min_radius_fraction 0, max_overlap_fraction 0, as by default).
struct OptimisedClumpOptions {
  int spheres = 10;      ///< number of spheres
  int resolution = 96;   ///< voxels along the longest bounding-box edge of the objective's sample grid
  int max_sweeps = 60;   ///< coordinate-descent sweeps over all spheres
  bool optimise = true;  ///< false = the greedy inscribed spheres only
  int restarts = 1;      ///< k-means starts tried besides the greedy one (seeds seed, seed+1, …); 0 = greedy only
  std::uint64_t seed = 1; ///< k-means++ seeding (std::mt19937_64)
  ClumpObjectiveWeights weights; ///< the surface refinement's objective (surface fit against mass properties)
  /// After the mass-first descent, descend again on the fine grid with `weights` (and one-sided moves).
  bool surface_refinement = true;
  /// Stages of the refinement: one descent per factor, with the surface terms of `weights` times it (the
  /// last should be 1). The default raises the symmetric-difference weight 3 → 10 → 30.
  std::vector<double> refinement_continuation = {0.1, 1.0 / 3, 1.0};
  /// Also start from the Ferellec–McDowell clump of the same sphere count (spheres touching the surface
  /// at vertices: a close surface fit) and let the descent correct its mass properties; the start with
  /// the lowest objective wins (it seldom does: Ferellec–McDowell's inscribed spheres are far from the
  /// particle's volume). false (default) = the greedy and k-means starts only.
  bool surface_start = false;
  /// Relocation rounds in the surface refinement: the least useful sphere is moved to the
  /// inside spot that covers the most uncovered particle voxels and everything is descended again, while
  /// the objective falls (0 = none, the generator before this option).
  int relocations = 0;
  /// The surface refinement also tries moving one side of a sphere (centre ±d/2 with radius ±d/2 along
  /// each axis) besides the single-coordinate steps.
  bool one_sided_moves = true;
  /// Smallest sphere radius as a fraction of d_eq = (6V/π)^(1/3) (dimensionless; 0 = one voxel/2). Moves
  /// below it are refused; a start's smaller spheres are grown to it first.
  double min_radius_fraction = 0;
  /// Largest overlap depth r_i + r_j − |c_i − c_j| of any two spheres as a fraction of d_eq (0 = no
  /// limit). Each start is made feasible by shrinking the spheres of too-deep pairs, and descent moves that
  /// would exceed it are refused, so every pair of the result meets it (on the sample grid; in length units
  /// within a voxel's rounding) unless spheres at min_radius_fraction prevent it.
  double max_overlap_fraction = 0;
};

/// Deterministic: the only randomness is k-means++ from `seed`; ties are broken by voxel index and by
/// start order; single-threaded.
/// \pre a closed, outward mesh. \throw InvalidInputError on bad options, or when the sample grid does not
/// resolve the particle: its inside voxels hold less than 50% or more than 150% of the mesh volume (a
/// particle thinner than about a voxel, e.g. a 100:1:1 needle at resolution 96; raise resolution).
Clump optimised_clump(const Mesh& mesh, const OptimisedClumpOptions& options = {});

} // namespace grainshape
