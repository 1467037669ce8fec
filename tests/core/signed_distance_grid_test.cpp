#include "grainshape/core/exceptions.h"
#include "grainshape/core/primitives.h"
#include "grainshape/core/signed_distance_grid.h"
#include "grainshape/core/transforms.h"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

using namespace grainshape;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

// Exact signed distance of the axis-aligned box with half extents b centred at c (flat faces, so the
// mesh is the solid itself): outside, the distance to the box; inside, minus the distance to the nearest face.
double box_sdf(const Eigen::Vector3d& p, const Eigen::Vector3d& b, const Eigen::Vector3d& c = Eigen::Vector3d::Zero()) {
  const Eigen::Vector3d q = (p - c).cwiseAbs() - b;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// Signed distance of the ideal torus (ring radius R, tube radius r) about z.
double torus_sdf(const Eigen::Vector3d& p, double R, double r) {
  const double rho = std::hypot(p(0), p(1));
  return std::hypot(rho - R, p(2)) - r;
}

} // namespace

TEST_CASE("signed distance: a box, exactly (analytic box distance)", "[core][signed_distance]") {
  const Mesh m = box(2, 1, 3, 2); // 1 × 0.5 × 1.5 half extents, faces split so that edges are not unique
  const MeshSignedDistance sd(m);
  const Eigen::Vector3d b(1, 0.5, 1.5);
  for (const Eigen::Vector3d p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.3, -0.2, 1.0), Eigen::Vector3d(2, 0, 0),
                                  Eigen::Vector3d(2, 1.5, 2.5), Eigen::Vector3d(-1.2, 0.1, -1.6),
                                  Eigen::Vector3d(0.99, 0.49, 1.49), Eigen::Vector3d(1, 0.2, 0.3)}) {
    INFO(p.transpose());
    CHECK_THAT(sd.signed_distance(p), WithinAbs(box_sdf(p, b), 1e-14));
    CHECK_THAT(sd.unsigned_distance(p), WithinAbs(std::abs(box_sdf(p, b)), 1e-14));
  }
  CHECK_THAT(sd.winding_number(Eigen::Vector3d(0.2, 0.1, 0.3)), WithinAbs(1.0, 1e-12));
  CHECK_THAT(sd.winding_number(Eigen::Vector3d(5, 1, -3)), WithinAbs(0.0, 1e-12));
  const Eigen::Vector3d c = sd.closest_point(Eigen::Vector3d(3, 0.1, 0.2));
  CHECK_THAT((c - Eigen::Vector3d(1, 0.1, 0.2)).norm(), WithinAbs(0.0, 1e-14));
}

TEST_CASE("signed_distance_grid: a rotated, translated box matches the analytic distance at every point",
          "[core][signed_distance]") {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(50, -30, 20);
  const Mesh m = transformed(box(2, 1, 3), R, t);
  SignedDistanceGridOptions o;
  o.spacing = 0.2;
  o.padding = 3;
  const SignedDistanceGrid g = signed_distance_grid(m, o);
  REQUIRE(g.values.size() == static_cast<std::size_t>(g.size[0]) * g.size[1] * g.size[2]);
  CHECK(g.spacing == 0.2);
  // Centred on the bounding box, which it exceeds by at least `padding` cells on every side.
  const Eigen::Vector3d lo = m.V.colwise().minCoeff().transpose(), hi = m.V.colwise().maxCoeff().transpose();
  for (int a = 0; a < 3; ++a) {
    CHECK(g.origin(a) <= lo(a) - 3 * 0.2 + 1e-12);
    CHECK(g.origin(a) + (g.size[a] - 1) * 0.2 >= hi(a) + 3 * 0.2 - 1e-12);
    CHECK_THAT(g.origin(a) + 0.5 * (g.size[a] - 1) * 0.2, WithinAbs(0.5 * (lo(a) + hi(a)), 1e-12));
  }
  double worst = 0;
  int inside = 0;
  for (int i = 0; i < g.size[0]; ++i)
    for (int j = 0; j < g.size[1]; ++j)
      for (int k = 0; k < g.size[2]; ++k) {
        const Eigen::Vector3d local = R.transpose() * (g.point(i, j, k) - t);
        const double want = box_sdf(local, Eigen::Vector3d(1, 0.5, 1.5));
        worst = std::max(worst, std::abs(g.value(i, j, k) - want));
        inside += g.value(i, j, k) < 0;
      }
  CHECK(worst < 1e-12);
  CHECK(inside > 0);
  // The sign spreads from points farther than h from the surface: few winding numbers are needed.
  CHECK(g.winding_queries < static_cast<std::int64_t>(g.values.size()) / 10);
}

TEST_CASE("signed_distance_grid: a torus (non-convex, genus 1) has the ideal torus's sign away from the surface",
          "[core][signed_distance]") {
  const Mesh m = torus(3, 1, 96, 48);
  SignedDistanceGridOptions o;
  o.spacing = 0.25;
  const SignedDistanceGrid g = signed_distance_grid(m, o);
  int checked = 0, wrong = 0;
  double worst = 0;
  for (int i = 0; i < g.size[0]; ++i)
    for (int j = 0; j < g.size[1]; ++j)
      for (int k = 0; k < g.size[2]; ++k) {
        const double want = torus_sdf(g.point(i, j, k), 3, 1);
        // The facets lie inside the ideal torus by about r(1 − cos(π/48)) + (R + r)(1 − cos(π/96)) ≈ 0.0043.
        worst = std::max(worst, std::abs(g.value(i, j, k) - want));
        if (std::abs(want) < 0.02) continue;
        ++checked;
        wrong += (g.value(i, j, k) < 0) != (want < 0);
      }
  CHECK(checked > 10000);
  CHECK(wrong == 0);
  CHECK(worst < 0.01);
  // The hole is outside.
  const MeshSignedDistance sd(m);
  CHECK_THAT(sd.signed_distance(Eigen::Vector3d::Zero()), WithinAbs(2.0, 0.005));
  CHECK_THAT(sd.winding_number(Eigen::Vector3d::Zero()), WithinAbs(0.0, 1e-12));
  CHECK_THAT(sd.winding_number(Eigen::Vector3d(3, 0, 0)), WithinAbs(1.0, 1e-12));
}

TEST_CASE("signed_distance_grid: spacing from d_eq, trilinear interpolation", "[core][signed_distance]") {
  const Mesh m = box(2, 2, 2);
  SignedDistanceGridOptions o;
  o.cells_per_d_eq = 8;
  const SignedDistanceGrid g = signed_distance_grid(m, o);
  const double d_eq = std::cbrt(6 * 8 / std::numbers::pi);
  CHECK_THAT(g.spacing, WithinRel(d_eq / 8, 1e-14));
  // At grid points interpolation returns the values; beyond the +x face (|y|, |z| < 1) φ = x − 1 is linear,
  // so it is exact there between grid points too.
  CHECK(interpolate(g, g.point(3, 4, 5)) == g.value(3, 4, 5));
  const Eigen::Vector3d p(1.3 * g.spacing + 1.0, 0.1, -0.2);
  if (p(0) < g.origin(0) + (g.size[0] - 1) * g.spacing) CHECK_THAT(interpolate(g, p), WithinAbs(p(0) - 1.0, 1e-12));
  // Clamped into the grid: far outside reads the boundary values.
  CHECK(interpolate(g, Eigen::Vector3d(1e3, 1e3, 1e3)) == g.value(g.size[0] - 1, g.size[1] - 1, g.size[2] - 1));
}

TEST_CASE("signed distance: bad input", "[core][signed_distance]") {
  Mesh open = box(1, 1, 1);
  open.F.conservativeResize(open.F.rows() - 1, 3);
  REQUIRE_THROWS_AS(MeshSignedDistance(open), TopologyError);
  Mesh inward = box(1, 1, 1);
  inward.F.col(1).swap(inward.F.col(2));
  REQUIRE_THROWS_AS(signed_distance_grid(inward), TopologyError);
  REQUIRE_THROWS_AS(MeshSignedDistance(Mesh{}), InvalidInputError);
  const Mesh m = box(1, 1, 1);
  SignedDistanceGridOptions o;
  o.padding = 0;
  REQUIRE_THROWS_AS(signed_distance_grid(m, o), InvalidInputError);
  o = {};
  o.spacing = std::nan("");
  REQUIRE_THROWS_AS(signed_distance_grid(m, o), InvalidInputError);
  o = {};
  o.cells_per_d_eq = 0;
  REQUIRE_THROWS_AS(signed_distance_grid(m, o), InvalidInputError);
  o = {};
  o.spacing = 1e-4; // 10^4 cells per axis
  REQUIRE_THROWS_AS(signed_distance_grid(m, o), InvalidInputError);
}
