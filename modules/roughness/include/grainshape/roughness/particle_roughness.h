#pragma once
/// \file particle_roughness.h
/// Roughness of a particle's own surface: heights of the mesh relative to a smoothed version of itself
/// (a low-pass of the same geometry with a cut-off length), and ISO 25178-2 height and hybrid parameters of
/// those heights per patch and area-weighted over the particle.

#include "grainshape/core/mesh.h"

#include <Eigen/Core>

#include <vector>

namespace grainshape::roughness {

/// The smoothed reference surface, one point per mesh vertex.
struct SurfaceReference {
  Vertices points;         ///< reference position of each vertex
  Vertices normals;        ///< unit outward normal of the reference there
  Eigen::VectorXd heights; ///< signed height of each vertex above the reference, along the normal (length units)
  Eigen::VectorXd areas;   ///< vertex areas (a third of the incident faces' areas), the weights of every mean
  double cutoff = 0;
};

/// Reference by second-order Gaussian regression: at each vertex, a quadric ζ(ξ, η) in the tangent frame of the
/// local mean normal is fitted by weighted least squares to the vertices within 0.75·λc, weights
/// area · exp(−π (d/(αλc))²), α = sqrt(ln 2/π), d the Euclidean distance (the Gaussian of ISO 16610-61 used as
/// the weight of a local polynomial regression, as in the Gaussian regression filters of ISO 16610-31/-71).
/// A quadric follows the particle's own curvature, so a smooth sphere gives zero heights (a plain Gaussian
/// average would shrink it). Neighbours facing away (normal · normal ≤ 0) are ignored, so thin plates are not
/// averaged across. Relief of wavelength λ passes with about 1 − exp(−π(αλc/λ)²).
/// \param mesh the particle's surface (length units); heights are measured at its vertices.
/// \param cutoff λc (length units): choose it between the relief to be measured and the particle's radius of
///        curvature (form and waviness longer than λc go into the reference).
/// \throw InvalidInputError for an empty or non-finite mesh, cutoff ≤ 0, or a vertex with fewer than 6
///        neighbours within 0.75·λc (cut-off too small for the mesh resolution).
[[nodiscard]] SurfaceReference surface_reference(const Mesh& mesh, double cutoff);

/// Areal parameters of the heights on one patch (vertex-area weighted; meaning as in ArealParameters).
struct PatchRoughness {
  int centre_vertex = -1;   ///< the vertex the patch is built around (−1 for the whole particle / the average)
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double area = 0;          ///< sum of the patch's vertex areas
  int vertices = 0;
  double Sa = 0, Sq = 0, Ssk = 0, Sku = 0, Sp = 0, Sv = 0, Sz = 0;
  double Sdq = 0;           ///< rms of the height gradient on the reference triangles (linear per face)
  double Sdr = 0;           ///< Σ face areas / Σ their projections onto the reference tangent plane − 1 (faces with all vertices in the patch)
};

struct ParticleRoughnessOptions {
  double cutoff = 0;             ///< λc of surface_reference (length units), required
  double patch_radius = 0;       ///< radius of each patch (length units); 0 = the cut-off
  std::vector<int> patch_centres;///< vertices to build patches around; empty = tile the whole surface
};

struct ParticleRoughness {
  std::vector<PatchRoughness> patches;
  PatchRoughness area_weighted;  ///< each parameter averaged over the patches weighted by patch area
  PatchRoughness whole;          ///< the parameters of all vertices taken together
  SurfaceReference reference;
};

/// Patches: given centres take the vertices within patch_radius (Euclidean, facing the same side);
/// otherwise the surface is tiled: centres are picked greedily in vertex order at least √3·patch_radius
/// apart and every vertex joins its nearest centre (tiles of about patch_radius).
/// \throw InvalidInputError as surface_reference, and for a centre index out of range.
[[nodiscard]] ParticleRoughness particle_roughness(const Mesh& mesh, const ParticleRoughnessOptions& options);

/// Parameters of a set of vertices (indices) with a reference already computed.
[[nodiscard]] PatchRoughness patch_roughness(const Mesh& mesh, const SurfaceReference& reference, const std::vector<int>& vertices);

} // namespace grainshape::roughness
