#pragma once
// Clustering of (near-)coincident vertices, shared by check_mesh (counting), repair (welding) and the
// readers (welding bit-identical corners).
#include "grainshape/core/mesh.h"
#include "grainshape/support/huge_page_allocator.h"

#include <cstdint>
#include <cstring>
#include <vector>

namespace grainshape::internal {

/// For each vertex, the index of the first vertex within `tolerance` (absolute length) of it.
/// tolerance == 0 merges only equal coordinates (-0.0 == +0.0), through a hash table of the coordinates'
/// bit patterns: linear time. tolerance > 0 uses a hash grid of cells a few tolerances wide, each vertex
/// compared with the representatives of its own cell and of the neighbouring cells it is within
/// tolerance of. Chains are not followed transitively: a vertex joins the earliest representative it is
/// near, so the result does not depend on hashing.
/// \pre every coordinate finite.
std::vector<int> representatives(const Vertices& V, double tolerance);

/// The table behind representatives(V, 0), usable one point at a time: insert(x, y, z) returns the
/// index of the first point inserted with equal coordinates (-0.0 == +0.0), or the new point's index.
/// Points are kept in insertion order in `points` (x y z each), so a reader can weld while it reads.
class ExactWelder {
public:
  /// `expected` points (a hint for the table size; it grows past it).
  explicit ExactWelder(std::size_t expected);

  int insert(double x, double y, double z) {
    const std::uint64_t h = hash(x, y, z);
    for (std::size_t s = h & mask_;; s = (s + 1) & mask_) {
      const int j = slots_[s];
      if (j < 0) {
        const int i = static_cast<int>(points.size() / 3);
        slots_[s] = i;
        points.push_back(x);
        points.push_back(y);
        points.push_back(z);
        if (points.size() / 3 * 2 > slots_.size()) grow();
        return i;
      }
      const double* p = &points[3 * static_cast<std::size_t>(j)];
      if (p[0] == x && p[1] == y && p[2] == z) return j;
    }
  }

  HugeVector<double> points;

private:
  static std::uint64_t bits(double x) {
    if (x == 0) x = 0; // -0.0 == +0.0: equal values, one bit pattern
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
  }
  static std::uint64_t hash(double x, double y, double z) {
    std::uint64_t h = bits(x) * 0x9E3779B97F4A7C15ull;
    h = (h ^ (h >> 29) ^ bits(y)) * 0xBF58476D1CE4E5B9ull;
    h = (h ^ (h >> 31) ^ bits(z)) * 0x94D049BB133111EBull;
    return h ^ (h >> 32);
  }
  void grow();

  HugeVector<int> slots_;
  std::size_t mask_ = 0;
};

} // namespace grainshape::internal
