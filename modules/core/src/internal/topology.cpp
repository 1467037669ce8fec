#include "internal/topology.h"
#include "grainshape/support/disjoint_set.h"
#include "grainshape/support/validate_mesh.h"

#include "grainshape/core/exceptions.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <tuple>

namespace grainshape::internal {

HugeVector<HalfEdge> sorted_half_edges(const Triangles& F) {
  const auto nf = F.rows();
  int max_index = -1;
  bool negative = false;
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      max_index = std::max(max_index, F(f, k));
      negative = negative || F(f, k) < 0;
    }
  HugeVector<HalfEdge> h;
  if (negative) { // not a mesh any caller should pass (they validate first); kept correct by sorting
    h.reserve(static_cast<size_t>(nf) * 3);
    for (Eigen::Index f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = F(f, k), b = F(f, (k + 1) % 3);
        if (a != b)
          h.push_back({std::min(a, b), std::max(a, b), static_cast<int>(f), static_cast<std::int8_t>(k), a < b});
      }
    std::sort(h.begin(), h.end(), [](const HalfEdge& x, const HalfEdge& y) {
      return std::tie(x.lo, x.hi, x.face, x.k) < std::tie(y.lo, y.hi, y.face, y.k);
    });
    return h;
  }
  // Counting sort by lo (faces visited in order, so each bucket is in (face, k) order), then a stable
  // insertion sort by hi inside each bucket: a bucket holds a vertex's edges towards higher indices,
  // a handful, so the whole is linear in the number of faces.
  std::vector<int> start(static_cast<size_t>(max_index) + 2, 0);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (a != b) ++start[static_cast<size_t>(std::min(a, b)) + 1];
    }
  for (size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
  h.resize(static_cast<size_t>(start.back()));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (a == b) continue;
      const int lo = std::min(a, b);
      h[static_cast<size_t>(fill[static_cast<size_t>(lo)]++)] = {lo, std::max(a, b), static_cast<int>(f),
                                                                 static_cast<std::int8_t>(k), a < b};
    }
  for (size_t v = 0; v + 1 < start.size(); ++v) {
    const auto first = h.begin() + start[v], last = h.begin() + start[v + 1];
    if (last - first > 32) { // a high-degree vertex (a fan's apex): no quadratic insertion sort
      std::stable_sort(first, last, [](const HalfEdge& x, const HalfEdge& y) { return x.hi < y.hi; });
      continue;
    }
    for (auto it = first + (first != last); it < last; ++it) {
      const HalfEdge x = *it;
      auto j = it;
      for (; j > first && (j - 1)->hi > x.hi; --j) *j = *(j - 1);
      *j = x;
    }
  }
  return h;
}

EdgeSummary summarize_edges(const HugeVector<HalfEdge>& h) {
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

EdgeSummary summarize_edges(const Triangles& F) { return summarize_edges(sorted_half_edges(F)); }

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
