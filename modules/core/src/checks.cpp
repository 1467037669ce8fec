#include "grainshape/core/checks.h"
#include "grainshape/support/disjoint_set.h"

#include "grainshape/core/mass_properties.h"
#include "internal/topology.h"
#include "internal/weld.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <tbb/task_group.h>
#include <vector>

namespace grainshape {
namespace {

using internal::find_root;

// A vertex is non-manifold when its incident faces form more than one edge-connected fan.
// Union-find over corners (face, vertex): corners of one vertex in faces sharing an edge at it are joined.
std::int64_t count_non_manifold_vertices(const Triangles& F, Eigen::Index nv,
                                         const internal::HugeVector<internal::HalfEdge>& h) {
  const auto nf = F.rows();
  std::vector<int> parent(static_cast<size_t>(3 * nf));
  std::iota(parent.begin(), parent.end(), 0);
  for (auto first = h.begin(); first != h.end();) {
    auto last = std::find_if(first, h.end(), [&](const internal::HalfEdge& x) {
      return x.lo != first->lo || x.hi != first->hi;
    });
    for (int v : {first->lo, first->hi}) {
      const int c0 = first->corner_of(v);
      for (auto it = std::next(first); it != last; ++it) {
        const int a = find_root(parent, c0), b = find_root(parent, it->corner_of(v));
        if (a != b) parent[b] = a;
      }
    }
    first = last;
  }
  std::vector<int> first_root(static_cast<size_t>(nv), -1);
  std::vector<char> bad(static_cast<size_t>(nv), 0);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = F(f, k);
      const int r = find_root(parent, static_cast<int>(3 * f + k));
      if (first_root[v] < 0) first_root[v] = r;
      else if (first_root[v] != r) bad[v] = 1;
    }
  return std::count(bad.begin(), bad.end(), 1);
}

// Faces with the same vertex set as an earlier face: the faces' sorted index triples, bucketed by their
// smallest index (a counting sort, linear), each bucket's few (middle, largest) pairs sorted; every
// repeat of a triple counts once.
std::int64_t count_duplicate_faces(const Triangles& F, Eigen::Index nv) {
  const auto nf = F.rows();
  std::vector<int> start(static_cast<size_t>(nv) + 1, 0);
  internal::HugeVector<std::array<int, 3>> key(static_cast<size_t>(nf));
  for (Eigen::Index f = 0; f < nf; ++f) {
    auto& t = key[static_cast<size_t>(f)];
    t = {F(f, 0), F(f, 1), F(f, 2)};
    std::sort(t.begin(), t.end());
    ++start[static_cast<size_t>(t[0]) + 1];
  }
  for (size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
  internal::HugeVector<std::pair<int, int>> rest(static_cast<size_t>(nf));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (const auto& t : key) rest[static_cast<size_t>(fill[static_cast<size_t>(t[0])]++)] = {t[1], t[2]};
  std::int64_t duplicates = 0;
  for (size_t v = 0; v + 1 < start.size(); ++v) {
    const auto first = rest.begin() + start[v], last = rest.begin() + start[v + 1];
    if (last - first < 2) continue;
    std::sort(first, last);
    for (auto it = first + 1; it < last; ++it) duplicates += *it == *(it - 1);
  }
  return duplicates;
}

} // namespace

MeshCheck check_mesh(const Mesh& mesh, const CheckOptions& options) {
  MeshCheck c;
  c.vertices = mesh.V.rows();
  c.faces = mesh.F.rows();
  for (Eigen::Index i = 0; i < mesh.V.rows() && c.finite; ++i)
    c.finite = mesh.V.row(i).allFinite();
  for (Eigen::Index f = 0; f < mesh.F.rows() && c.indices_valid; ++f)
    for (int k = 0; k < 3; ++k)
      if (mesh.F(f, k) < 0 || mesh.F(f, k) >= mesh.V.rows()) c.indices_valid = false;
  if (mesh.V.rows() > 0 && c.finite) {
    c.bbox_min = mesh.V.colwise().minCoeff().transpose();
    c.bbox_max = mesh.V.colwise().maxCoeff().transpose();
  }
  if (!c.indices_valid || mesh.F.rows() == 0) return c; // nothing below is defined
  const double diag = (c.bbox_max - c.bbox_min).norm();
  // The self-intersection test, the costliest check, runs beside the others (it reads the mesh only).
  tbb::task_group tasks;
  std::int64_t self_intersections = -1;
  if (c.finite && options.self_intersections) tasks.run([&] { self_intersections = count_self_intersections(mesh); });

  // Edges, boundary, non-manifold and orientation (the half-edges freed before the next step).
  {
    const auto h = internal::sorted_half_edges(mesh.F);
    const auto e = internal::summarize_edges(h);
    c.edges = e.edges;
    c.boundary_edges = e.boundary;
    c.non_manifold_edges = e.non_manifold;
    c.inconsistent_edges = e.inconsistent;
    c.non_manifold_vertices = count_non_manifold_vertices(mesh.F, mesh.V.rows(), h);
  }

  // Isolated vertices.
  std::vector<char> used(static_cast<size_t>(mesh.V.rows()), 0);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) used[mesh.F(f, k)] = 1;
  const auto used_count = std::count(used.begin(), used.end(), 1);
  c.isolated_vertices = c.vertices - used_count;
  used = {};

  // Degenerate faces: repeated index or area below tolerance · diag².
  const double min_area = options.degenerate_area_tolerance * diag * diag;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const int a = mesh.F(f, 0), b = mesh.F(f, 1), d = mesh.F(f, 2);
    if (a == b || b == d || a == d) {
      ++c.degenerate_faces;
      continue;
    }
    if (!c.finite) continue;
    const Eigen::Vector3d n =
        (mesh.V.row(b) - mesh.V.row(a)).transpose().cross((mesh.V.row(d) - mesh.V.row(a)).transpose());
    if (0.5 * n.norm() <= min_area) ++c.degenerate_faces;
  }

  c.duplicate_faces = count_duplicate_faces(mesh.F, mesh.V.rows());

  // Duplicate vertices within tolerance.
  if (c.finite) {
    const auto rep = internal::representatives(mesh.V, options.duplicate_tolerance * diag);
    for (size_t i = 0; i < rep.size(); ++i)
      if (rep[i] != static_cast<int>(i)) ++c.duplicate_vertices;
  }

  int ncomp = 0;
  internal::face_components(mesh.F, mesh.V.rows(), &ncomp);
  c.components = ncomp;
  c.euler_characteristic = used_count - c.edges + c.faces;
  c.closed = c.boundary_edges == 0 && c.non_manifold_edges == 0;
  c.manifold = c.non_manifold_edges == 0 && c.non_manifold_vertices == 0;
  c.oriented = c.inconsistent_edges == 0 && c.non_manifold_edges == 0;
  if (c.closed && c.manifold && c.components == 1 && c.euler_characteristic % 2 == 0)
    c.genus = (2 - c.euler_characteristic) / 2;
  if (c.finite) {
    c.signed_volume = signed_volume(mesh);
    c.outward = c.closed && c.oriented && c.signed_volume > 0;
  }
  tasks.wait();
  c.self_intersecting_face_pairs = self_intersections;
  return c;
}

} // namespace grainshape
