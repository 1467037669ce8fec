#include "internal/topology.h"
#include "grainshape/support/disjoint_set.h"
#include "grainshape/support/validate_mesh.h"

#include "grainshape/core/exceptions.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace grainshape::internal {

std::vector<HalfEdge> sorted_half_edges(const Triangles& F) {
  std::vector<HalfEdge> h;
  h.reserve(static_cast<size_t>(F.rows()) * 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (a == b) continue;
      h.push_back({std::min(a, b), std::max(a, b), static_cast<int>(f), k, a < b});
    }
  }
  std::sort(h.begin(), h.end(), [](const HalfEdge& x, const HalfEdge& y) {
    if (x.lo != y.lo) return x.lo < y.lo;
    if (x.hi != y.hi) return x.hi < y.hi;
    return x.face < y.face;
  });
  return h;
}

EdgeSummary summarize_edges(const Triangles& F) {
  const auto h = sorted_half_edges(F);
  EdgeSummary s;
  for (size_t i = 0; i < h.size();) {
    size_t j = i;
    while (j < h.size() && h[j].lo == h[i].lo && h[j].hi == h[i].hi) ++j;
    const size_t n = j - i;
    ++s.edges;
    if (n == 1) ++s.boundary;
    else if (n > 2) ++s.non_manifold;
    else if (h[i].forward == h[i + 1].forward) ++s.inconsistent;
    i = j;
  }
  return s;
}

bool is_closed(const Triangles& F) {
  const auto s = summarize_edges(F);
  return F.rows() > 0 && s.boundary == 0 && s.non_manifold == 0;
}

namespace {
using internal::find_root;
} // namespace

std::vector<int> face_components(const Triangles& F, Eigen::Index num_vertices, int* count) {
  std::vector<int> parent(static_cast<size_t>(num_vertices));
  std::iota(parent.begin(), parent.end(), 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const int r0 = find_root(parent, F(f, 0));
    for (int k = 1; k < 3; ++k) {
      const int r = find_root(parent, F(f, k));
      if (r != r0) parent[r] = r0;
    }
  }
  std::vector<int> id_of_root(parent.size(), -1);
  std::vector<int> comp(static_cast<size_t>(F.rows()));
  int n = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const int r = find_root(parent, F(f, 0));
    if (id_of_root[r] < 0) id_of_root[r] = n++;
    comp[f] = id_of_root[r];
  }
  if (count) *count = n;
  return comp;
}

void validate_points(const Vertices& V, const char* what) { require_finite_points(V, what); }

void validate_mesh(const Mesh& mesh, const char* what) { require_valid_mesh(mesh, what); }

} // namespace grainshape::internal
