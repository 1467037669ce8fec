#pragma once
/// \file star_intersection.h
/// Volume of the intersection of a closed triangle mesh with a solid that is star-shaped about a point,
/// by signed cones (docs/roundness.md, "Harkness–Zervos by signed cones"): without constructing the
/// intersection surface, so in time linear in the two meshes' sizes.
///
/// Method. For a closed, consistently oriented surface ∂P and a solid S star-shaped about the origin o,
/// V(P ∩ S) = Σ_f sign(f) · V(conv(o, f) ∩ S) over the faces f of ∂P, sign(f) the orientation of the
/// tetrahedron (o, f). This is the signed-tetrahedron volume formula (Lien & Kajiya 1984) with every
/// tetrahedron clipped to S: along a ray from o, the indicator of P is Σ_c sign_c [t < t_c] over its
/// crossings c with ∂P, and S is the segment [0, r_S(u)], so ∫ 1_P 1_S t² dt = Σ_c sign_c min(t_c, r_S)³ / 3.
/// P need not be star-shaped or convex, nor contain o. When S is a triangle mesh star-shaped about o,
/// S ∩ cone(g) = conv(o, g) for each of its faces g, so each clipped tetrahedron is a sum over the faces g
/// whose cones meet cone(f) of V(conv(o, f) ∩ conv(o, g)): the triangle f clipped to cone(g) (three
/// planes through o), its part beyond g's plane clipped off and projected onto that plane, and cone
/// volumes (written so that coplanar f and g need no decision which side each point is on). Exact in exact arithmetic; in double precision every term is a few rounded operations on
/// coordinates relative to o, so the volume agrees with a corefinement of the two meshes to rounding
/// (validation/roundness_speed: ≤ 6.4e-16 of V(S) on the timing set; tests/roundness require 1e-11).
///
/// On a self-intersecting surface the sum is ∫ w(x) dx over S with w the winding number of ∂P — the
/// quantity that the divergence-theorem volume and moments of the same surface report.
///
/// References:
/// - \cite LienKajiya1984 S. Lien, J.T. Kajiya (1984), "A symbolic method for calculating the integral
///   properties of arbitrary nonconvex polyhedra", IEEE Computer Graphics and Applications 4(10), 35–42.
/// - \cite VanOosterom1983 the solid angle of a triangle (the star-shapedness check below).

#include <grainshape/core/mesh.h>

#include <Eigen/Core>

#include <memory>

namespace grainshape {

namespace internal {
struct StarShapedSolidAccess;
}

/// Whether every ray from `centre` leaves the closed mesh `star` exactly once, with margin: every face
/// is seen counter-clockwise from `centre` (det(a − c, b − c, d − c) > 1e-12 · |a − c||b − c||d − c|)
/// and their solid angles sum to 4π within 1e-9 (a surface that winds once around the centre).
/// \throw InvalidInputError on an empty mesh, bad indices or non-finite coordinates or centre.
bool is_star_shaped_about(const Mesh& star, const Eigen::Vector3d& centre);

/// V(P ∩ S) (length³) for the solid P bounded by the closed, outward mesh `particle` and the solid S
/// bounded by `star`, star-shaped about `centre` (is_star_shaped_about). Faces are processed in parallel
/// (TBB); the sum is taken in face order, so the result does not depend on the thread count.
/// \throw InvalidInputError on empty or non-finite input, bad indices, a non-finite centre, or when `star`
///        is not star-shaped about `centre`; TopologyError when `particle` is open, non-manifold or
///        not outward.
double star_intersection_volume(const Mesh& particle, const Mesh& star, const Eigen::Vector3d& centre);

/// A star-shaped solid prepared once (per face: its plane, the three planes of its cone, its neighbours)
/// for the intersection volumes of many particles with it.
class StarShapedSolid {
public:
  /// \throw InvalidInputError on an empty mesh, bad indices, non-finite coordinates or centre, or when
  ///        `star` is not star-shaped about `centre` (is_star_shaped_about).
  StarShapedSolid(const Mesh& star, const Eigen::Vector3d& centre);
  StarShapedSolid(StarShapedSolid&&) noexcept;
  StarShapedSolid& operator=(StarShapedSolid&&) noexcept;
  ~StarShapedSolid();

  /// As star_intersection_volume(particle, star, centre). Thread-safe (const).
  double intersection_volume(const Mesh& particle) const;
  const Eigen::Vector3d& centre() const;

private:
  friend struct internal::StarShapedSolidAccess;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace grainshape
