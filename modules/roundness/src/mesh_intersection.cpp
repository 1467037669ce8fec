// The module's only CGAL translation unit: exact-predicate corefinement of two closed meshes.
#include "grainshape/roundness/angularity.h"

#include "internal/mesh_adjacency.h"

#include <grainshape/core/exceptions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace grainshape {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

// `shift` is subtracted from every vertex: see intersection_volume.
SurfaceMesh to_surface_mesh(const Mesh& m, const Eigen::RowVector3d& shift, const char* which) {
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> v(static_cast<std::size_t>(m.num_vertices()));
  for (Eigen::Index i = 0; i < m.num_vertices(); ++i) {
    const Eigen::RowVector3d p = m.V.row(i) - shift;
    v[static_cast<std::size_t>(i)] = sm.add_vertex(Kernel::Point_3(p(0), p(1), p(2)));
  }
  for (Eigen::Index f = 0; f < m.num_faces(); ++f)
    if (sm.add_face(v[m.F(f, 0)], v[m.F(f, 1)], v[m.F(f, 2)]) == SurfaceMesh::null_face())
      throw TopologyError(std::string("intersection_volume (mesh ") + which + "): face " + std::to_string(f) +
                          " cannot be added (inconsistent orientation or non-manifold)");
  return sm;
}

/// The volume a closed, outward surface mesh encloses, independent of the order of its faces and of the
/// rotation of each face's vertex list. Corefinement's output order follows its internal hash maps, which
/// differs between runs with different heap layouts (seen: a last-digit change of the Harkness–Zervos
/// overlap when only an output path on the command line got longer); PMP::volume sums in that order.
/// Here each triangle starts at its lexicographically smallest vertex, the triangles are sorted, and the
/// signed tetrahedra are summed with Neumaier's compensation.
double canonical_volume(const SurfaceMesh& m) {
  using Triangle = std::array<double, 9>;
  std::vector<Triangle> triangles;
  triangles.reserve(m.number_of_faces());
  for (const auto f : m.faces()) {
    std::array<std::array<double, 3>, 3> v;
    int k = 0;
    for (const auto vd : CGAL::vertices_around_face(m.halfedge(f), m)) {
      if (k == 3) throw SolverError("intersection_volume: the intersection has a face that is not a triangle");
      const auto& p = m.point(vd);
      v[static_cast<std::size_t>(k++)] = {p.x(), p.y(), p.z()};
    }
    if (k != 3) throw SolverError("intersection_volume: the intersection has a face that is not a triangle");
    const std::size_t first = static_cast<std::size_t>(std::min_element(v.begin(), v.end()) - v.begin());
    Triangle t;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t c = 0; c < 3; ++c) t[3 * i + c] = v[(first + i) % 3][c];
    triangles.push_back(t);
  }
  std::sort(triangles.begin(), triangles.end());
  double sum = 0, compensation = 0;
  for (const Triangle& t : triangles) {
    const double term = (t[0] * (t[4] * t[8] - t[5] * t[7]) - t[1] * (t[3] * t[8] - t[5] * t[6]) +
                         t[2] * (t[3] * t[7] - t[4] * t[6])) / 6.0;
    const double s2 = sum + term;
    compensation += std::abs(sum) >= std::abs(term) ? (sum - s2) + term : (term - s2) + sum;
    sum = s2;
  }
  return sum + compensation;
}

} // namespace

double intersection_volume(const Mesh& a, const Mesh& b) {
  internal::require_solid(a, "intersection_volume (mesh a)");
  internal::require_solid(b, "intersection_volume (mesh b)");
  // Corefine and integrate about the centre of the two meshes' bounding box, not the origin: the
  // constructed intersection points are rounded to the spacing of doubles at their coordinates, and
  // PMP::volume sums tetrahedra with the origin, which cancels catastrophically far from it (a particle
  // of size 7 at 7e8 gave an overlap of 210 for a true 24). Far from the origin the shift is exact
  // (Sterbenz), so the volume is that of the meshes as stored.
  const Eigen::RowVector3d lo = a.V.colwise().minCoeff().cwiseMin(b.V.colwise().minCoeff());
  const Eigen::RowVector3d hi = a.V.colwise().maxCoeff().cwiseMax(b.V.colwise().maxCoeff());
  const Eigen::RowVector3d shift = 0.5 * lo + 0.5 * hi;
  SurfaceMesh sa = to_surface_mesh(a, shift, "a"), sb = to_surface_mesh(b, shift, "b"), out;
  try {
    const bool ok = PMP::corefine_and_compute_intersection(sa, sb, out,
                                                           CGAL::parameters::throw_on_self_intersection(true),
                                                           CGAL::parameters::throw_on_self_intersection(true));
    if (!ok) throw SolverError("intersection_volume: the intersection is not a valid closed mesh");
  } catch (const PMP::Corefinement::Self_intersection_exception&) {
    throw SolverError("intersection_volume: an input mesh self-intersects");
  } catch (const CGAL::Failure_exception& e) {
    throw SolverError(std::string("intersection_volume: CGAL failed: ") + e.what());
  }
  if (out.number_of_faces() == 0) return 0;
  return canonical_volume(out);
}

} // namespace grainshape
