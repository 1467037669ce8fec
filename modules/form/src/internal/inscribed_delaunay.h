#pragma once
// Certified largest inscribed sphere of a non-convex solid by Delaunay refinement (private to the form
// module; the method is documented in inscribed_sphere.h and docs/form.md).
#include "grainshape/core/mesh.h"
#include "grainshape/form/bounding_sphere.h"

namespace grainshape::internal {

struct DelaunayBoundResult {
  Sphere sphere;            ///< inside the solid; radius = its centre's distance to the surface
  double upper_bound = 0;   ///< no sphere inside the solid is larger (certified, see the .cpp)
  long long samples = 0;    ///< surface samples in the final triangulation
  int rounds = 0;           ///< refinement rounds run
};

/// \pre mesh closed, consistently oriented outward (checked by the caller).
DelaunayBoundResult delaunay_bound_maximum(const Mesh& mesh, double relative_gap, long long max_samples);

} // namespace grainshape::internal
