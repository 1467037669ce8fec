#pragma once
/// \file mesh_adjacency.h
/// Vertex rings, edge counts, normals and input checks shared by the roundness module (not installed).

#include <grainshape/core/mesh.h>

#include <string>
#include <vector>

namespace grainshape::internal {

/// Throws InvalidInputError (message starting with `where`) on an empty mesh, an index out of range, a
/// non-finite coordinate, a face with a repeated vertex or zero area, or a vertex that is in no face.
void validate_mesh(const Mesh& mesh, const std::string& where);

struct MeshAdjacency {
  std::vector<std::vector<int>> neighbours; ///< per vertex, sorted, the vertices sharing an edge with it
  int boundary_edges = 0;                   ///< undirected edges in one face
  int non_manifold_edges = 0;               ///< undirected edges in three or more faces
};

MeshAdjacency build_adjacency(const Mesh& mesh);

/// validate_mesh, then TopologyError (message starting with `where`) unless the mesh is a closed
/// manifold enclosing a positive volume (outward).
void require_solid(const Mesh& mesh, const std::string& where);

/// Unit vertex normals: the sum of the incident faces' (unnormalised) cross products, normalised.
Vertices area_weighted_normals(const Mesh& mesh);

/// Connected components of the vertices with flag[i] true, joined by mesh edges between flagged vertices.
std::vector<std::vector<int>> flagged_components(const MeshAdjacency& adj, const std::vector<char>& flag);

} // namespace grainshape::internal
