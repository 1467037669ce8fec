#include "grainshape/roundness/angularity.h"

#include "internal/mesh_adjacency.h"
#include "internal/star_intersection.h"

#include <grainshape/core/exceptions.h>
#include <grainshape/core/primitives.h>
#include <grainshape/core/mass_properties.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <mutex>
#include <optional>

namespace grainshape {

namespace {

/// icosphere(1, level), built once per level (the same vertices and faces on every call), and the
/// star-shaped solid it bounds about the origin, prepared once for the signed-cone overlap.
struct UnitIcosphere {
  Mesh mesh;
  std::optional<StarShapedSolid> solid; ///< empty if (never seen) the icosphere failed the check
};

const UnitIcosphere& unit_icosphere(int level) {
  static std::array<std::once_flag, 8> once;
  static std::array<UnitIcosphere, 8> spheres;
  const auto l = static_cast<std::size_t>(level);
  std::call_once(once[l], [&] {
    spheres[l].mesh = icosphere(1.0, level);
    if (is_star_shaped_about(spheres[l].mesh, Eigen::Vector3d::Zero()))
      spheres[l].solid.emplace(spheres[l].mesh, Eigen::Vector3d::Zero());
  });
  return spheres[l];
}

} // namespace

std::string to_string(OverlapMethod m) {
  switch (m) {
  case OverlapMethod::Cones: return "cones";
  case OverlapMethod::Corefinement: return "corefinement";
  }
  return "unknown";
}

OverlapMethod overlap_method_from_string(const std::string& name) {
  if (name == "cones") return OverlapMethod::Cones;
  if (name == "corefinement") return OverlapMethod::Corefinement;
  throw InvalidInputError("unknown overlap method '" + name + "' (valid: cones, corefinement)");
}

double kong_fonseca_angularity(const Mesh& mesh, const Curvature& c, double inscribed_radius, double tolerance) {
  if (!(inscribed_radius > 0) || !std::isfinite(inscribed_radius))
    throw InvalidInputError("kong_fonseca_angularity: inscribed radius must be finite and > 0");
  if (!(tolerance >= 0)) throw InvalidInputError("kong_fonseca_angularity: tolerance must be ≥ 0");
  if (c.face_H.size() != mesh.num_faces())
    throw InvalidInputError("kong_fonseca_angularity: the curvature has " + std::to_string(c.face_H.size()) +
                            " faces, the mesh " + std::to_string(mesh.num_faces()));
  const double threshold = (1 + tolerance) / inscribed_radius;
  double sharp = 0, total = 0;
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), d = mesh.V.row(mesh.F(f, 2));
    const double area = 0.5 * (b - a).cross(d - a).norm();
    total += area;
    if (c.face_H(f) > threshold) sharp += area;
  }
  if (!(total > 0)) throw InvalidInputError("kong_fonseca_angularity: the mesh has no area");
  return sharp / total;
}

HarknessZervosAngularity harkness_zervos_angularity(const Mesh& mesh, const HarknessZervosOptions& o) {
  if (o.ellipsoid_subdivisions < 2 || o.ellipsoid_subdivisions > 7)
    throw InvalidInputError("harkness_zervos_angularity: ellipsoid_subdivisions must be in [2, 7], got " +
                            std::to_string(o.ellipsoid_subdivisions));
  HarknessZervosAngularity h;
  h.ellipsoid = o.fitted ? *o.fitted : fit_ellipsoid(mesh, o.ellipsoid);
  const UnitIcosphere& unit = unit_icosphere(o.ellipsoid_subdivisions);
  Mesh e = unit.mesh;
  const Eigen::Matrix3d A = h.ellipsoid.axes * h.ellipsoid.semi_axes.asDiagonal();
  for (Eigen::Index i = 0; i < e.V.rows(); ++i)
    e.V.row(i) = (A * e.V.row(i).transpose() + h.ellipsoid.center).transpose();
  if (A.determinant() < 0) e.F.col(1).swap(e.F.col(2)); // keep the ellipsoid outward
  h.ellipsoid_volume = signed_volume(e);
  std::optional<double> overlap;
  const double det = A.determinant();
  const Eigen::Matrix3d Ainv = A.inverse();
  if (o.method == OverlapMethod::Cones && unit.solid && std::isfinite(det) && det != 0 && Ainv.allFinite() &&
      h.ellipsoid.center.allFinite()) {
    // The checks and messages of intersection_volume's first mesh, so that both methods refuse alike.
    internal::require_solid(mesh, "intersection_volume (mesh a)");
    // E = A·S + c for the unit icosphere S, so V(P ∩ E) = |det A| · V(A⁻¹(P − c) ∩ S); when det A < 0
    // the mapped surface is inside out and its signed sum is −V(A⁻¹(P − c) ∩ S).
    Mesh unit_frame;
    unit_frame.F = mesh.F;
    unit_frame.V = (mesh.V.rowwise() - h.ellipsoid.center.transpose()) * Ainv.transpose();
    overlap = det * internal::StarShapedSolidAccess::signed_cone_sum(*unit.solid, unit_frame);
  }
  h.method = overlap ? OverlapMethod::Cones : OverlapMethod::Corefinement;
  h.overlap_volume = overlap ? *overlap : intersection_volume(mesh, e);
  h.overlap_ratio = h.overlap_volume / h.ellipsoid_volume;
  h.angularity = 1 - h.overlap_ratio;
  return h;
}

} // namespace grainshape
