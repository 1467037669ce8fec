#pragma once
// Disjoint-set forest over 0 … n−1 kept as a parent array (Tarjan 1975), shared by the modules that group
// faces, corners or tetrahedra (core: checks, repair, topology; form: inscribed sphere; imaging: tetrahedral
// bodies). Private to the modules (modules/support is header-only and not installed).

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

namespace grainshape::internal {

/// The root of x's set, halving the path on the way (each visited node points to its grandparent).
/// \pre parent[i] is a valid index for every i; parent[r] == r for every root r.
inline int find_root(std::vector<int>& parent, int x) {
  while (parent[static_cast<std::size_t>(x)] != x) {
    parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    x = parent[static_cast<std::size_t>(x)];
  }
  return x;
}

/// The forest with a deterministic union: the root of a merged set is its lowest index.
struct DisjointSets {
  std::vector<int> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) { return find_root(parent, x); }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
};

} // namespace grainshape::internal
