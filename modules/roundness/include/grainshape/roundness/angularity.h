#pragma once
/// \file angularity.h
/// Angularity indices: the share of the surface sharper than the inscribed sphere (Kong & Fonseca 2018)
/// and the overlap of the particle with its fitted ellipsoid (Harkness & Zervos), plus the exact
/// intersection volume of two closed meshes they need.
///
/// References:
/// - \cite KongFonseca2018 D. Kong, J. Fonseca (2018), "Quantification of the morphology of shelly
///   carbonate sands using 3D images", Géotechnique 68(3), 249–261: A = Σ_j A_j [H_j > 1/R_in] / Σ_j A_j.
/// - \cite HarknessZervos J. Harkness, A. Zervos, as listed in the shape-index table of Angelidakis
///   (2021): the overlap volume of the particle and its fitted ellipsoid relative to the ellipsoid's
///   volume. The original publication has not been checked; the index reported here is 1 − that ratio
///   so that, like the other angularities, it is 0 for an ellipsoid (and a sphere) and grows with shape
///   departing from it; the ratio itself is returned too.
/// - \cite Loriot2019 S. Loriot, M. Rouxel-Labbé, J. Tournois, I.O. Yaz (2019), "Polygon Mesh Processing",
///   CGAL User and Reference Manual (corefinement and Boolean operations).
/// - \cite LienKajiya1984 signed tetrahedra (star_intersection.h: the default overlap method).

#include <grainshape/core/mesh.h>
#include <grainshape/form/ellipsoid_fit.h>
#include <grainshape/roundness/curvature.h>

#include <optional>
#include <string>

namespace grainshape {

/// Kong & Fonseca 2018 angularity: Σ_j A_j [face_H_j > (1 + tolerance)/R_in] / Σ_j A_j over faces j
/// (dimensionless, in [0, 1]). `tolerance` plays the role of RoundnessOptions::corner_tolerance.
/// \param mesh the particle's surface; \param curvature its curvature (compute_curvature), face_H per face of `mesh`.
/// \param inscribed_radius R_in (length units, > 0).
/// \param tolerance relative margin above 1/R_in (dimensionless, ≥ 0).
/// \throw InvalidInputError when R_in ≤ 0, tolerance < 0 or curvature.face_H does not match the faces.
double kong_fonseca_angularity(const Mesh& mesh, const Curvature& curvature, double inscribed_radius,
                               double tolerance = 0.05);

/// Volume of the intersection of the solids bounded by two closed, outward, self-intersection-free
/// meshes, by CGAL's corefinement (exact predicates, double constructions) and the divergence theorem.
/// \throw InvalidInputError on empty or non-finite input; TopologyError when either mesh is open,
///        non-manifold or not outward; SolverError when corefinement fails (self-intersections).
double intersection_volume(const Mesh& a, const Mesh& b);

/// How V(P ∩ E) is computed. Both give the volume of the intersection of the two polyhedra (the particle
/// and the meshed ellipsoid); they agree to rounding (docs/roundness.md).
enum class OverlapMethod {
  /// Signed cones (star_intersection.h): each face's tetrahedron with the ellipsoid's centre clipped to
  /// the meshed ellipsoid, which is star-shaped about its centre. Linear time, parallel, no constructed
  /// surface; 5–57× faster than corefinement on one thread (validation/roundness_speed). Falls back to
  /// Corefinement when the ellipsoid's map is not invertible or not finite (a zero semi-axis). On a
  /// self-intersecting particle it integrates the winding number, where corefinement may refuse.
  Cones,
  /// CGAL corefinement of the two meshes, then the volume of the intersection (intersection_volume).
  Corefinement,
};

/// "cones", "corefinement".
std::string to_string(OverlapMethod m);
/// \throw InvalidInputError for an unknown name (the message lists the valid ones).
OverlapMethod overlap_method_from_string(const std::string& name);

struct HarknessZervosOptions {
  /// Which fitted ellipsoid (fit_ellipsoid); `ellipsoid.method` defaults to the inertia-equivalent one
  /// (Potticary, Zervos & Harkness 2015).
  EllipsoidOptions ellipsoid = [] {
    EllipsoidOptions o;
    o.method = EllipsoidMethod::Inertia;
    return o;
  }();
  /// The ellipsoid is meshed as an icosphere of this level (20·4^s faces) mapped onto it, in [2, 7].
  int ellipsoid_subdivisions = 5;
  /// An ellipsoid already fitted to this mesh with `ellipsoid` (characterise's, say): used instead of
  /// fitting it again. \pre equal to fit_ellipsoid(mesh, ellipsoid) when set.
  std::optional<Ellipsoid> fitted;
  /// How V(P ∩ E) is computed.
  OverlapMethod method = OverlapMethod::Cones;
};

struct HarknessZervosAngularity {
  double angularity = 0;       ///< 1 − overlap_ratio (dimensionless)
  double overlap_ratio = 0;    ///< V(P ∩ E) / V(E), V(E) of the meshed ellipsoid
  double overlap_volume = 0;   ///< V(P ∩ E) (length³)
  double ellipsoid_volume = 0; ///< volume of the meshed ellipsoid (length³)
  Ellipsoid ellipsoid;         ///< the fitted ellipsoid
  /// The method that computed overlap_volume: the one asked for, or Corefinement when Cones fell back.
  OverlapMethod method = OverlapMethod::Cones;
};

/// Harkness & Zervos angularity of a closed, outward particle mesh.
/// \throw as fit_ellipsoid and intersection_volume (the particle's checks and their messages are those
///        of intersection_volume's mesh a, for both methods; only corefinement refuses self-intersections
///        near the ellipsoid's surface, SolverError); InvalidInputError on bad options.
HarknessZervosAngularity harkness_zervos_angularity(const Mesh& mesh, const HarknessZervosOptions& options = {});

} // namespace grainshape
