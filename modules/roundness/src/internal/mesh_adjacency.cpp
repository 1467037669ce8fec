#include "internal/mesh_adjacency.h"

#include <grainshape/core/exceptions.h>
#include <grainshape/core/mass_properties.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "grainshape/support/validate_mesh.h"

namespace grainshape::internal {

void validate_mesh(const Mesh& mesh, const std::string& where) {
  require_valid_mesh(mesh, where);
  const Eigen::Index n = mesh.num_vertices();
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  double diag2 = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).squaredNorm();
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      used[static_cast<std::size_t>(mesh.F(f, k))] = 1;
    }
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    if (!((b - a).cross(c - a).norm() > 1e-14 * diag2))
      throw InvalidInputError(where + ": face " + std::to_string(f) + " is degenerate (zero area)");
  }
  for (Eigen::Index v = 0; v < n; ++v)
    if (!used[static_cast<std::size_t>(v)])
      throw InvalidInputError(where + ": vertex " + std::to_string(v) + " is in no face");
}

MeshAdjacency build_adjacency(const Mesh& mesh) {
  MeshAdjacency adj;
  adj.neighbours.resize(static_cast<std::size_t>(mesh.num_vertices()));
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3);
      adj.neighbours[a].push_back(b);
      adj.neighbours[b].push_back(a);
    }
  // Each face with the edge {a, b} puts b once into a's list: after sorting, the length of b's run is the
  // number of faces on the edge (counted at its smaller vertex).
  for (std::size_t a = 0; a < adj.neighbours.size(); ++a) {
    auto& nb = adj.neighbours[a];
    std::sort(nb.begin(), nb.end());
    for (std::size_t i = 0; i < nb.size();) {
      std::size_t j = i;
      while (j < nb.size() && nb[j] == nb[i]) ++j;
      if (static_cast<std::size_t>(nb[i]) > a) {
        if (j - i == 1) ++adj.boundary_edges;
        if (j - i > 2) ++adj.non_manifold_edges;
      }
      i = j;
    }
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
  }
  return adj;
}

void require_solid(const Mesh& m, const std::string& where) {
  validate_mesh(m, where);
  const MeshAdjacency adj = build_adjacency(m);
  if (adj.boundary_edges > 0 || adj.non_manifold_edges > 0)
    throw TopologyError(where + ": not a closed manifold (" + std::to_string(adj.boundary_edges) + " boundary, " +
                        std::to_string(adj.non_manifold_edges) + " non-manifold edges)");
  if (!(signed_volume(m) > 0)) throw TopologyError(where + ": not outward (enclosed volume ≤ 0)");
}

Vertices area_weighted_normals(const Mesh& mesh) {
  Vertices N = Vertices::Zero(mesh.num_vertices(), 3);
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    const Eigen::RowVector3d n = (b - a).cross(c - a).transpose();
    for (int k = 0; k < 3; ++k) N.row(mesh.F(f, k)) += n;
  }
  for (Eigen::Index i = 0; i < N.rows(); ++i) {
    const double len = N.row(i).norm();
    if (len > 0) N.row(i) /= len;
  }
  return N;
}

std::vector<std::vector<int>> flagged_components(const MeshAdjacency& adj, const std::vector<char>& flag) {
  std::vector<std::vector<int>> out;
  std::vector<char> seen(flag.size(), 0);
  for (std::size_t s = 0; s < flag.size(); ++s) {
    if (!flag[s] || seen[s]) continue;
    std::vector<int> comp{static_cast<int>(s)};
    seen[s] = 1;
    for (std::size_t k = 0; k < comp.size(); ++k)
      for (const int j : adj.neighbours[comp[k]])
        if (flag[j] && !seen[j]) {
          seen[j] = 1;
          comp.push_back(j);
        }
    out.push_back(std::move(comp));
  }
  return out;
}

} // namespace grainshape::internal
