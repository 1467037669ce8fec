#pragma once
// Disjoint-set forest over 0 … n−1 kept as a parent array (Tarjan 1975), shared by the core sources that
// group faces or corners (checks, repair, topology).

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

} // namespace grainshape::internal
