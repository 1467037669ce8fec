#pragma once
// The one check of a Mesh (or a point array) a module does before it trusts it, with one wording for every
// module: "<what>: mesh has no vertices", "<what>: mesh has no faces", "<what>: vertex i has a non-finite
// coordinate", "<what>: face f has vertex index v out of range [0, n)". `what` names the caller
// ("mass_properties", "hausdorff_distance: mesh a"). Header-only, private (modules/support).
#include <grainshape/core/exceptions.h>
#include <grainshape/core/mesh.h>

#include <cmath>
#include <string>

namespace grainshape::internal {

/// InvalidInputError naming the first vertex with a non-finite coordinate.
inline void require_finite_points(const Vertices& V, const std::string& what) {
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(V(i, k)))
        throw InvalidInputError(what + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
}

/// InvalidInputError naming the first face with a vertex index outside [0, vertices).
inline void require_valid_indices(const Triangles& F, Eigen::Index vertices, const std::string& what) {
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= vertices)
        throw InvalidInputError(what + ": face " + std::to_string(f) + " has vertex index " + std::to_string(F(f, k)) +
                                " out of range [0, " + std::to_string(vertices) + ")");
}

/// Vertices and faces present, coordinates finite, indices in range.
inline void require_valid_mesh(const Mesh& mesh, const std::string& what) {
  if (mesh.V.rows() == 0) throw InvalidInputError(what + ": mesh has no vertices");
  if (mesh.F.rows() == 0) throw InvalidInputError(what + ": mesh has no faces");
  require_finite_points(mesh.V, what);
  require_valid_indices(mesh.F, mesh.V.rows(), what);
}

} // namespace grainshape::internal
