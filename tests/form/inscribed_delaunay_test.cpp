// Largest inscribed sphere by the certified Delaunay bound (InscribedMethod::DelaunayBound): the radius
// it returns and the upper bound it certifies bracket analytic truth on non-convex solids with known
// inscribed spheres (a dumbbell prism whose two maxima differ by 7e-4, an L-shaped prism, a flat box), on convex solids against the exact Chebyshev LP, and under random rigid motions.
#include "form/test_solids.h"

#include <grainshape/core/checks.h>
#include <grainshape/core/exceptions.h>
#include <grainshape/core/primitives.h>
#include <grainshape/form/inscribed_sphere.h>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <vector>

using namespace grainshape;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

InscribedSphere delaunay(const Mesh& m, double gap = 1e-4) {
  InscribedOptions o;
  o.method = InscribedMethod::DelaunayBound;
  o.relative_gap = gap;
  return maximal_inscribed_sphere(m, o);
}

/// The prism of height h over a simple polygon made of convex pieces (each a list of outline indices,
/// counter-clockwise, fanned from its first vertex); `outline` is the polygon, counter-clockwise.
Mesh prism(const std::vector<Eigen::Vector2d>& outline, const std::vector<std::vector<int>>& pieces, double h) {
  const int n = static_cast<int>(outline.size());
  std::vector<std::array<int, 3>> faces;
  for (const auto& piece : pieces)
    for (size_t k = 1; k + 1 < piece.size(); ++k) {
      faces.push_back({piece[0] + n, piece[k] + n, piece[k + 1] + n}); // top, normal +z
      faces.push_back({piece[0], piece[k + 1], piece[k]});             // bottom, normal −z
    }
  for (int i = 0; i < n; ++i) { // walls, outward for a counter-clockwise outline
    const int j = (i + 1) % n;
    faces.push_back({i, j, j + n});
    faces.push_back({i, j + n, i + n});
  }
  Mesh m;
  m.V.resize(2 * n, 3);
  for (int i = 0; i < n; ++i) {
    m.V.row(i) << outline[static_cast<size_t>(i)].x(), outline[static_cast<size_t>(i)].y(), 0;
    m.V.row(i + n) << outline[static_cast<size_t>(i)].x(), outline[static_cast<size_t>(i)].y(), h;
  }
  m.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) m.F(static_cast<Eigen::Index>(f), k) = faces[f][static_cast<size_t>(k)];
  return m;
}

/// Two square cells, 1 × 1 and s × s, joined by a 1 × 0.1 neck, extruded to height 1: the inscribed
/// spheres of the cells are 0.5 and s/2, the neck's 0.05. The larger cell's sphere touches the faces
/// y = ±0.5, z = 0, z = 1 and x = −1.5 or the neck's rim: its centre (x, 0, 0.5) may slide over
/// −1 ≤ x ≤ −1 + 0.5 − √(0.5² − 0.05²) ≈ −0.9975.
Mesh dumbbell(double s) {
  const std::vector<Eigen::Vector2d> outline = {
      {-1.5, -0.5}, {-0.5, -0.5}, {-0.5, -0.05}, {0.5, -0.05}, {0.5, -s / 2}, {0.5 + s, -s / 2},
      {0.5 + s, s / 2}, {0.5, s / 2}, {0.5, 0.05}, {-0.5, 0.05}, {-0.5, 0.5}, {-1.5, 0.5}};
  return prism(outline, {{0, 1, 2, 9, 10, 11}, {2, 3, 8, 9}, {5, 6, 7, 8, 3, 4}}, 1.0);
}

} // namespace

TEST_CASE("dumbbell prism: the larger of two maxima 7e-4 apart, certified, under any pose", "[inscribed_delaunay]") {
  const double s = 0.9993; // the smaller cell's sphere is s/2 = 0.49965, 7e-4 below the larger's 0.5
  const Mesh base = dumbbell(s);
  CheckOptions co;
  const MeshCheck c = check_mesh(base, co);
  REQUIRE(c.closed);
  REQUIRE(c.oriented);
  REQUIRE(c.signed_volume > 0);
  REQUIRE(c.self_intersecting_face_pairs == 0);
  std::mt19937_64 rng(7);
  for (int pose = 0; pose < 6; ++pose) {
    const test::Pose p = pose == 0 ? test::Pose{Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()} : test::random_pose(rng);
    const InscribedSphere r = delaunay(test::posed(base, p));
    CAPTURE(pose, r.sphere.radius, r.upper_bound);
    REQUIRE(r.method == InscribedMethod::DelaunayBound);
    REQUIRE_THAT(r.sphere.radius, WithinAbs(0.5, 1e-9));
    const Eigen::Vector3d centre = p.R.transpose() * (r.sphere.center - p.t);
    REQUIRE(centre.x() >= -1 - 1e-6);
    REQUIRE(centre.x() <= -1 + 0.5 - std::sqrt(0.25 - 0.0025) + 1e-6);
    REQUIRE_THAT(centre.y(), WithinAbs(0.0, 1e-6));
    REQUIRE_THAT(centre.z(), WithinAbs(0.5, 1e-6));
    // The certificate proves the answer is the global maximum: no sphere is larger than the bound, and
    // the bound is below the other cell's maximum scaled up by the gap.
    REQUIRE(r.upper_bound >= 0.5);
    REQUIRE(r.upper_bound <= 0.5 * (1 + 1e-4) + 1e-9);
  }
}

TEST_CASE("L-shaped prism: the circle through the reflex corner", "[inscribed_delaunay]") {
  // Arms 2 × 0.8 and 0.6 × 2 (overlapping in the corner), height 3: the widest circle of the L touches
  // the outer walls x = 0, y = 0 and the reflex corner (0.6, 0.8): centre (r, r) with
  // (0.6 − r)² + (0.8 − r)² = r², r = 1.4 − √0.96 ≈ 0.42020 (more than the 0.8-wide arm's 0.4), and the
  // prism is tall enough (3 > 2r) for the sphere to be that circle's.
  const std::vector<Eigen::Vector2d> outline = {{0, 0}, {2, 0}, {2, 0.8}, {0.6, 0.8}, {0.6, 2}, {0, 2}};
  const Mesh m = prism(outline, {{0, 1, 2, 3}, {0, 3, 4, 5}}, 3.0);
  const InscribedSphere r = delaunay(m);
  CAPTURE(r.sphere.radius, r.upper_bound);
  const double truth = 1.4 - std::sqrt(0.96);
  REQUIRE_THAT(r.sphere.radius, WithinAbs(truth, 1e-9));
  REQUIRE(r.upper_bound >= truth);
  REQUIRE(r.upper_bound <= truth * (1 + 1e-4) + 1e-9);
}

TEST_CASE("convex solids: the Delaunay bound brackets the exact Chebyshev LP", "[inscribed_delaunay]") {
  std::mt19937_64 rng(11);
  const std::vector<Mesh> solids = {ellipsoid(2, 1.5, 1, 3), platonic(Platonic::Icosahedron),
                                    test::posed(ellipsoid(3, 1, 0.7, 3), test::random_pose(rng))};
  for (const Mesh& m : solids) {
    InscribedOptions lp_options;
    lp_options.method = InscribedMethod::ChebyshevLp;
    const InscribedSphere lp = maximal_inscribed_sphere(m, lp_options);
    const InscribedSphere r = delaunay(m);
    CAPTURE(lp.sphere.radius, r.sphere.radius, r.upper_bound);
    REQUIRE(r.sphere.radius <= lp.sphere.radius * (1 + 1e-12));
    REQUIRE(r.upper_bound >= lp.sphere.radius * (1 - 1e-12));
    REQUIRE_THAT(r.sphere.radius, WithinRel(lp.sphere.radius, 1e-4));
    REQUIRE(lp.upper_bound == lp.sphere.radius);
  }
}

TEST_CASE("Delaunay bound: the gap option is honoured and checked", "[inscribed_delaunay]") {
  const Mesh t = torus(3, 1, 60, 24);
  for (const double gap : {1e-2, 1e-4}) {
    const InscribedSphere r = delaunay(t, gap);
    CAPTURE(gap, r.sphere.radius, r.upper_bound);
    REQUIRE(r.upper_bound >= r.sphere.radius);
    REQUIRE(r.upper_bound - r.sphere.radius <= gap * r.sphere.radius + 1e-10);
    // The polygonal tube's inscribed radius: the cross-section's inradius cos(π/24) minus the inner
    // chord's sagitta 2(1 − cos(π/60)), at least.
    REQUIRE(r.upper_bound >= std::cos(std::acos(-1.0) / 24) - 2 * (1 - std::cos(std::acos(-1.0) / 60)));
    REQUIRE(r.sphere.radius <= 1);
  }
  InscribedOptions bad;
  bad.method = InscribedMethod::DelaunayBound;
  bad.relative_gap = 0;
  REQUIRE_THROWS_AS(maximal_inscribed_sphere(t, bad), InvalidInputError);
  bad.relative_gap = 1e-4;
  bad.max_samples = -1;
  REQUIRE_THROWS_AS(maximal_inscribed_sphere(t, bad), InvalidInputError);
}

TEST_CASE("Delaunay bound: a sample cap still returns an inside sphere and a valid bound", "[inscribed_delaunay]") {
  // Two parallel faces far apart in the slab of a flat box make every point of the mid-plane a maximum:
  // a tight certificate would need samples everywhere, so the cap stops refinement early.
  const Mesh m = box(10, 10, 1, 2);
  InscribedOptions o;
  o.method = InscribedMethod::DelaunayBound;
  o.max_samples = 200;
  const InscribedSphere r = maximal_inscribed_sphere(m, o);
  CAPTURE(r.sphere.radius, r.upper_bound);
  REQUIRE_THAT(r.sphere.radius, WithinAbs(0.5, 1e-9));
  REQUIRE(r.upper_bound >= 0.5);
}
