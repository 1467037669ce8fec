#pragma once
// What several form methods of one particle need, computed once by characterise and handed to them: the
// convex hull of the vertices and the mass properties of the solid. Each method computes its own when a
// piece is absent, so the public functions and characterise give bit-identical results.
#include "grainshape/core/convex_hull.h"
#include "grainshape/core/mass_properties.h"
#include "grainshape/core/mesh.h"
#include "grainshape/form/ellipsoid_fit.h"
#include "grainshape/form/inscribed_sphere.h"
#include "grainshape/form/obb.h"

namespace grainshape::internal {

struct SharedPieces {
  const ConvexHull* hull = nullptr;     ///< convex_hull(mesh.V) with default options
  const MassProperties* mass = nullptr; ///< mass_properties(mesh) with default options (double, density 1)
  /// > 0 when the caller has checked that the mesh is closed and consistently oriented with this
  /// (positive) signed volume, so the inscribed sphere need not check it again.
  double checked_solid_volume = 0;
};

Obb oriented_bounding_box(const Mesh& mesh, const ObbOptions& options, const SharedPieces& shared);
Ellipsoid fit_ellipsoid(const Mesh& mesh, const EllipsoidOptions& options, const SharedPieces& shared);
InscribedSphere maximal_inscribed_sphere(const Mesh& mesh, const InscribedOptions& options, const SharedPieces& shared);

} // namespace grainshape::internal
