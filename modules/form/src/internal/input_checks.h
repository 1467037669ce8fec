#pragma once
// Input validation for the form algorithms (ellipsoid fit, bounding and inscribed spheres): the checks
// every function needs before it trusts a Mesh, with messages that name the caller.
#include "grainshape/core/exceptions.h"
#include "grainshape/core/mesh.h"
#include "grainshape/support/validate_mesh.h"

#include <cmath>
#include <string>

namespace grainshape::internal {

/// Throws InvalidInputError on fewer than `min_points` points or the first non-finite coordinate.
inline void require_points(const Vertices& V, Eigen::Index min_points, const char* what) {
  if (V.rows() < min_points)
    throw InvalidInputError(std::string(what) + ": need at least " + std::to_string(min_points) +
                            " points, got " + std::to_string(V.rows()));
  require_finite_points(V, what);
}

/// Throws InvalidInputError when the mesh has no faces or a face index is out of range.
inline void require_faces(const Mesh& mesh, const char* what) {
  if (mesh.F.rows() == 0) throw InvalidInputError(std::string(what) + ": mesh has no faces");
  require_valid_indices(mesh.F, mesh.V.rows(), what);
}

} // namespace grainshape::internal
