#pragma once
// Edge-based connectivity queries shared by checks, repair and mass properties.
#include "grainshape/core/mesh.h"
#include "grainshape/support/huge_page_allocator.h"

#include <cstdint>
#include <vector>

namespace grainshape::internal {

/// One half-edge of a face: the undirected key (lo < hi), its face, and whether the face runs lo→hi.
struct HalfEdge {
  int lo, hi;
  int face;
  std::int8_t k; // the edge runs from corner k to corner (k+1)%3 of the face
  bool forward;  // lo → hi
  [[nodiscard]] int corner_of(int v) const { return 3 * face + ((v == lo) == forward ? k : (k + 1) % 3); }
};

/// All half-edges of non-degenerate edges (v_i != v_j), sorted by (lo, hi, face, k). Linear time (a
/// counting sort by lo, then each vertex's few edges by hi) when no index is negative.
HugeVector<HalfEdge> sorted_half_edges(const Triangles& F);

struct EdgeSummary {
  std::int64_t edges = 0;        // distinct undirected edges
  std::int64_t boundary = 0;     // in one face
  std::int64_t non_manifold = 0; // in three or more faces
  std::int64_t inconsistent = 0; // in two faces that traverse it the same way
};

EdgeSummary summarize_edges(const Triangles& F);
/// The same from sorted_half_edges(F), for a caller that needs the half-edges too.
EdgeSummary summarize_edges(const HugeVector<HalfEdge>& sorted);

/// Every edge in exactly two faces (orientation not considered).
bool is_closed(const Triangles& F);

/// Union-find over face indices: faces sharing a vertex are in one component.
/// Returns the component id of each face (0..count-1, numbered by first face) and sets *count.
std::vector<int> face_components(const Triangles& F, Eigen::Index num_vertices, int* count);

} // namespace grainshape::internal
