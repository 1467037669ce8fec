// CGAL translation unit: bounded-error Hausdorff distance (Polygon_mesh_processing/distance.h).
#include "grainshape/fidelity/hausdorff.h"

#include "cgal_surface_mesh.h"

#include <CGAL/Polygon_mesh_processing/distance.h>

#include <cmath>

#include "grainshape/support/validate_mesh.h"

namespace grainshape {

namespace {

void check_input(const Mesh& m, const char* which) {
  internal::require_valid_mesh(m, std::string("hausdorff_distance: mesh ") + which);
}

/// A Surface_mesh from any triangle list (the Hausdorff distance does not need a manifold): every face is
/// added with its own three vertices when add_face refuses it, so soups and non-manifold meshes work.
internal::SurfaceMesh soup(const Mesh& m) {
  internal::SurfaceMesh sm;
  std::vector<internal::SurfaceMesh::Vertex_index> v(static_cast<std::size_t>(m.num_vertices()));
  for (Eigen::Index i = 0; i < m.num_vertices(); ++i)
    v[static_cast<std::size_t>(i)] = sm.add_vertex(internal::Kernel::Point_3(m.V(i, 0), m.V(i, 1), m.V(i, 2)));
  for (Eigen::Index f = 0; f < m.num_faces(); ++f) {
    const auto a = v[static_cast<std::size_t>(m.F(f, 0))], b = v[static_cast<std::size_t>(m.F(f, 1))],
               c = v[static_cast<std::size_t>(m.F(f, 2))];
    if (a == b || b == c || a == c) continue; // a point or a segment: covered by its neighbours' edges
    if (sm.add_face(a, b, c) == internal::SurfaceMesh::null_face())
      sm.add_face(sm.add_vertex(sm.point(a)), sm.add_vertex(sm.point(b)), sm.add_vertex(sm.point(c)));
  }
  return sm;
}

} // namespace

HausdorffDistance hausdorff_distance(const Mesh& a, const Mesh& b, double relative_error) {
  check_input(a, "a");
  check_input(b, "b");
  if (!(relative_error > 0) || !std::isfinite(relative_error))
    throw InvalidInputError("hausdorff_distance: relative_error must be positive and finite");
  const Eigen::Vector3d lo = a.V.colwise().minCoeff().cwiseMin(b.V.colwise().minCoeff()).transpose();
  const Eigen::Vector3d hi = a.V.colwise().maxCoeff().cwiseMax(b.V.colwise().maxCoeff()).transpose();
  double diagonal = (hi - lo).norm();
  if (!(diagonal > 0)) diagonal = 1;
  const double bound = relative_error * diagonal;
  const internal::SurfaceMesh sa = soup(a), sb = soup(b);
  namespace PMP = CGAL::Polygon_mesh_processing;
  HausdorffDistance h;
  h.error_bound = bound;
  h.a_to_b = PMP::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(sa, sb, bound);
  h.b_to_a = PMP::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(sb, sa, bound);
  h.symmetric = std::max(h.a_to_b, h.b_to_a);
  return h;
}

} // namespace grainshape
