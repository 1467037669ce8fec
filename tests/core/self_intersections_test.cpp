// The grid broad phase of count_self_intersections against the definition — the sum over every pair of
// faces of the test on that pair alone (a two-face mesh with the same vertex indices) — on interpenetrating
// solids, a large face spanning many cells (the box_intersection_d path) and faces crowded into one cell
// (the fallback), where the count is known by construction.
#include "core/test_meshes.h"

#include <grainshape/core/checks.h>
#include <grainshape/core/primitives.h>

#include <catch2/catch.hpp>

using namespace grainshape;

namespace {

Mesh concat(const Mesh& a, const Mesh& b) {
  Mesh m;
  m.V.resize(a.V.rows() + b.V.rows(), 3);
  m.V << a.V, b.V;
  m.F.resize(a.F.rows() + b.F.rows(), 3);
  m.F << a.F, (b.F.array() + static_cast<int>(a.V.rows())).matrix();
  return m;
}

// Intersecting pairs among faces [0, nf) × [first, nf), each decided on its own.
std::int64_t pairwise(const Mesh& m, Eigen::Index first = 0) {
  std::int64_t n = 0;
  Mesh two;
  two.V = m.V;
  two.F.resize(2, 3);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (Eigen::Index g = std::max(f + 1, first); g < m.F.rows(); ++g) {
      two.F.row(0) = m.F.row(f);
      two.F.row(1) = m.F.row(g);
      n += count_self_intersections(two);
    }
  return n;
}

} // namespace

TEST_CASE("grid broad phase: every intersecting pair once", "[checks][self_intersections]") {
  SECTION("two interpenetrating icospheres, and one rotated against the other") {
    const Mesh a = icosphere(1, 1);
    const Mesh m = concat(a, test::shifted(a, Eigen::Vector3d(0.7, 0.3, 0.1)));
    const auto n = count_self_intersections(m);
    REQUIRE(n > 0);
    REQUIRE(n == pairwise(m));
    std::mt19937_64 rng(5);
    Mesh r = icosphere(0.8, 1);
    r.V = r.V * test::random_rotation(rng).transpose();
    const Mesh q = concat(a, test::shifted(r, Eigen::Vector3d(0.9, 0, 0)));
    REQUIRE(count_self_intersections(q) == pairwise(q));
  }
  SECTION("a large triangle through a fine sphere") {
    Mesh m = icosphere(1, 3);
    REQUIRE(count_self_intersections(m) == 0);
    const auto nv = m.V.rows();
    const auto nf = m.F.rows();
    m.V.conservativeResize(nv + 3, 3);
    m.V.row(nv) << -3, -3, 0.1;
    m.V.row(nv + 1) << 3, -3, 0.2;
    m.V.row(nv + 2) << 0, 4, 0.15;
    m.F.conservativeResize(nf + 1, 3);
    m.F.row(nf) << static_cast<int>(nv), static_cast<int>(nv + 1), static_cast<int>(nv + 2);
    const auto n = count_self_intersections(m);
    REQUIRE(n > 40); // the plane cuts the sphere along a circle of ~2π / 0.1 faces' length
    REQUIRE(n == pairwise(m, nf));
  }
  SECTION("3,000 tiny parallel triangles in one cell, pierced by one, beside a coarse solid") {
    // The coarse box's faces make the mean face large, so the tiny ones crowd one cell.
    Mesh m = test::shifted(box(100, 100, 100, 1), Eigen::Vector3d(500, 0, 0));
    const int k = 3000;
    auto nv = m.V.rows(), nf = m.F.rows();
    m.V.conservativeResize(nv + 3 * k + 3, 3);
    m.F.conservativeResize(nf + k + 1, 3);
    for (int i = 0; i < k; ++i) {
      const double z = 1e-3 * i;
      m.V.row(nv + 3 * i) << 0, 0, z;
      m.V.row(nv + 3 * i + 1) << 1, 0, z;
      m.V.row(nv + 3 * i + 2) << 0, 1, z;
      m.F.row(nf + i) << static_cast<int>(nv + 3 * i), static_cast<int>(nv + 3 * i + 1),
          static_cast<int>(nv + 3 * i + 2);
    }
    const auto p = nv + 3 * k;
    m.V.row(p) << 0.2, 0.2, -1;
    m.V.row(p + 1) << 0.3, 0.2, 3;
    m.V.row(p + 2) << 0.2, 0.3, 3;
    m.F.row(nf + k) << static_cast<int>(p), static_cast<int>(p + 1), static_cast<int>(p + 2);
    REQUIRE(count_self_intersections(m) == k);
  }
}
