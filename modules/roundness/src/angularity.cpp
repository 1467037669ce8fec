#include "grainshape/roundness/angularity.h"

#include <grainshape/core/exceptions.h>
#include <grainshape/core/primitives.h>
#include <grainshape/core/mass_properties.h>

#include <Eigen/Dense>

#include <cmath>

namespace grainshape {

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
  Mesh e = icosphere(1.0, o.ellipsoid_subdivisions);
  const Eigen::Matrix3d A = h.ellipsoid.axes * h.ellipsoid.semi_axes.asDiagonal();
  for (Eigen::Index i = 0; i < e.V.rows(); ++i)
    e.V.row(i) = (A * e.V.row(i).transpose() + h.ellipsoid.center).transpose();
  if (A.determinant() < 0) e.F.col(1).swap(e.F.col(2)); // keep the ellipsoid outward
  h.ellipsoid_volume = signed_volume(e);
  h.overlap_volume = intersection_volume(mesh, e);
  h.overlap_ratio = h.overlap_volume / h.ellipsoid_volume;
  h.angularity = 1 - h.overlap_ratio;
  return h;
}

} // namespace grainshape
