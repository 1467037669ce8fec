#include "internal/weld.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace grainshape::internal {

ExactWelder::ExactWelder(std::size_t expected) {
  std::size_t size = 16;
  while (size < 2 * expected) size *= 2;
  slots_.assign(size, -1);
  mask_ = size - 1;
  points.reserve(3 * expected);
}

void ExactWelder::grow() {
  HugeVector<int> old(2 * slots_.size(), -1);
  old.swap(slots_);
  mask_ = slots_.size() - 1;
  const int n = static_cast<int>(points.size() / 3);
  for (int i = 0; i < n; ++i) {
    const double* p = &points[3 * static_cast<std::size_t>(i)];
    std::size_t s = hash(p[0], p[1], p[2]) & mask_;
    while (slots_[s] >= 0) s = (s + 1) & mask_;
    slots_[s] = i;
  }
}

namespace {

// Open-addressing map from a grid cell to the latest representative stored in it (the others follow
// through `next`). A slot holds only that vertex's index: the cell is recomputed from the vertex by
// `cell_of`, the same arithmetic that placed it, which keeps the table at 4 bytes a slot.
template <class CellOf>
class CellTable {
public:
  CellTable(std::size_t expected, CellOf cell_of) : cell_of_(cell_of) {
    std::size_t size = 16;
    while (size < 2 * expected) size *= 2;
    head_.assign(size, -1);
    mask_ = size - 1;
  }
  /// The head of the cell's list, or -1.
  int find(const std::array<std::int64_t, 3>& c) const {
    for (std::size_t s = hash(c) & mask_;; s = (s + 1) & mask_) {
      if (head_[s] < 0) return -1;
      if (cell_of_(head_[s]) == c) return head_[s];
    }
  }
  /// Puts i (in cell c) at the head of its cell's list; returns the previous head (-1 when the cell was
  /// empty).
  int push(const std::array<std::int64_t, 3>& c, int i) {
    std::size_t s = hash(c) & mask_;
    for (; head_[s] >= 0; s = (s + 1) & mask_)
      if (cell_of_(head_[s]) == c) {
        const int previous = head_[s];
        head_[s] = i;
        return previous;
      }
    head_[s] = i;
    if (++used_ * 2 > head_.size()) grow();
    return -1;
  }

private:
  static std::size_t hash(const std::array<std::int64_t, 3>& c) {
    std::uint64_t h = static_cast<std::uint64_t>(c[0]) * 0x9E3779B97F4A7C15ull;
    h = (h ^ (h >> 29) ^ static_cast<std::uint64_t>(c[1])) * 0xBF58476D1CE4E5B9ull;
    h = (h ^ (h >> 31) ^ static_cast<std::uint64_t>(c[2])) * 0x94D049BB133111EBull;
    return static_cast<std::size_t>(h ^ (h >> 32));
  }
  void grow() {
    std::vector<int> head(2 * head_.size(), -1);
    head.swap(head_);
    mask_ = head_.size() - 1;
    for (int i : head) {
      if (i < 0) continue;
      std::size_t s = hash(cell_of_(i)) & mask_;
      while (head_[s] >= 0) s = (s + 1) & mask_;
      head_[s] = i;
    }
  }

  CellOf cell_of_;
  std::vector<int> head_;
  std::size_t mask_ = 0, used_ = 0;
};

} // namespace

std::vector<int> representatives(const Vertices& V, double tolerance) {
  const auto n = static_cast<int>(V.rows());
  std::vector<int> rep(static_cast<size_t>(n));
  if (n == 0) return rep;
  const Eigen::RowVector3d lo = V.colwise().minCoeff();
  const double extent = (V.colwise().maxCoeff() - lo).maxCoeff();
  // Cells are counted from the box corner; a tolerance below ~1e-17 of the extent is no tolerance.
  if (!(tolerance > 1e-17 * extent)) tolerance = 0;
  if (!(tolerance > 0)) {
    ExactWelder welder(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) rep[static_cast<size_t>(i)] = welder.insert(V(i, 0), V(i, 1), V(i, 2));
    // insert() numbers the distinct points 0, 1, ...; the representative is the first vertex of each.
    std::vector<int> first(welder.points.size() / 3, -1);
    for (int i = 0; i < n; ++i) {
      int& f = first[static_cast<size_t>(rep[static_cast<size_t>(i)])];
      if (f < 0) f = i;
      rep[static_cast<size_t>(i)] = f;
    }
    return rep;
  }
  // Cells of `cell_factor` tolerances: a vertex lies within tolerance of at most one neighbouring cell
  // per axis, and of none on most axes, so it looks at about 1.25³ ≈ 2 cells instead of 27. A
  // neighbour is looked at when the vertex is within tolerance of the shared face, with a slack far
  // above the rounding of the cell coordinate (a few ulps of it), so no vertex within tolerance is
  // missed and the result is that of a search of every vertex.
  constexpr double cell_factor = 8;
  const double inv = 1.0 / (cell_factor * tolerance), tol2 = tolerance * tolerance;
  const auto cell_of = [&](int i) {
    std::array<std::int64_t, 3> c;
    for (int k = 0; k < 3; ++k) c[k] = static_cast<std::int64_t>(std::floor((V(i, k) - lo[k]) * inv));
    return c;
  };
  CellTable<decltype(cell_of)> grid(static_cast<std::size_t>(n), cell_of);
  std::vector<int> next(static_cast<size_t>(n), -1); // the next representative of the same cell
  for (int i = 0; i < n; ++i) {
    const std::array<std::int64_t, 3> c = cell_of(i);
    int from[3], to[3];
    for (int k = 0; k < 3; ++k) {
      const double u = (V(i, k) - lo[k]) * inv;
      const double cu = static_cast<double>(c[k]);
      const double reach = 1.0 / cell_factor + 0.01 + 1e-12 * std::abs(u);
      from[k] = u - cu <= reach ? -1 : 0;
      to[k] = cu + 1 - u <= reach ? 1 : 0;
    }
    int best = i;
    for (int dx = from[0]; dx <= to[0]; ++dx)
      for (int dy = from[1]; dy <= to[1]; ++dy)
        for (int dz = from[2]; dz <= to[2]; ++dz)
          for (int j = grid.find({c[0] + dx, c[1] + dy, c[2] + dz}); j >= 0; j = next[static_cast<size_t>(j)])
            if (j < best && (V.row(i) - V.row(j)).squaredNorm() <= tol2) best = j;
    rep[static_cast<size_t>(i)] = best;
    if (best == i) next[static_cast<size_t>(i)] = grid.push(c, i); // only representatives are stored
  }
  return rep;
}

} // namespace grainshape::internal
