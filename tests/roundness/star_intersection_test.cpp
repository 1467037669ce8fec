#include "roundness/test_shapes.h"

#include <grainshape/core/exceptions.h>
#include <grainshape/core/mass_properties.h>
#include <grainshape/core/primitives.h>
#include <grainshape/core/transforms.h>
#include <grainshape/roundness/angularity.h>
#include <grainshape/roundness/curvature.h>
#include <grainshape/roundness/star_intersection.h>

#include <catch2/catch.hpp>
#include <tbb/global_control.h>

#include <cmath>
#include <string>
#include <vector>

using namespace grainshape;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

/// The signed-cone volume against corefinement (tests/roundness/angularity_test.cpp checks that one on
/// boxes): both are the volume of the intersection of the same two polyhedra, so they differ by rounding.
constexpr double kAgreement = 1e-11; // relative to the star's volume; 6.4e-16 seen (validation/roundness_speed)

Mesh inside_out(Mesh m) {
  m.F.col(1).swap(m.F.col(2));
  return m;
}

} // namespace

TEST_CASE("star intersection volume is exact on boxes", "[angularity][star]") {
  const Mesh a = box(1, 1, 1);
  const Eigen::Vector3d d1(0.5, 0, 0), d2(0.5, 0.25, -0.5);
  CHECK_THAT(star_intersection_volume(a, translated(a, d1), d1), WithinRel(0.5, 1e-12));
  CHECK_THAT(star_intersection_volume(a, translated(a, d2), d2), WithinRel(0.5 * 0.75 * 0.5, 1e-12));
  // A unit square and the same turned 45°: a regular octagon of area 2(√2 − 1); either may be the star.
  const Mesh turned = transformed(box(1, 1, 2), test::rotation(M_PI / 4, 0, 0), Eigen::Vector3d::Zero());
  CHECK_THAT(star_intersection_volume(a, turned, Eigen::Vector3d::Zero()), WithinRel(2 * (std::sqrt(2.0) - 1), 1e-12));
  CHECK_THAT(star_intersection_volume(turned, a, Eigen::Vector3d(0.1, -0.2, 0.3)),
             WithinRel(2 * (std::sqrt(2.0) - 1), 1e-12));
  // Disjoint, and the star's centre anywhere inside it.
  // (Disjoint, the cones from the star's centre still cross the star: the terms cancel to rounding.)
  CHECK_THAT(star_intersection_volume(a, translated(a, Eigen::Vector3d(3, 0, 0)), Eigen::Vector3d(3, 0, 0)),
             WithinAbs(0, 1e-15));
  // Faces of the particle on the star's faces' planes (the shared planes y, z = ±0.5 above) count once.
  CHECK_THAT(star_intersection_volume(a, a, Eigen::Vector3d(0.1, 0.2, 0.3)), WithinRel(1.0, 1e-12));
  CHECK_THAT(star_intersection_volume(box(4, 4, 4), a, Eigen::Vector3d(0.3, 0.3, -0.4)), WithinRel(1.0, 1e-12));
  CHECK_THAT(star_intersection_volume(a, box(4, 4, 4, 3), Eigen::Vector3d(1.9, -1.9, 0)), WithinRel(1.0, 1e-12));
}

TEST_CASE("star intersection volume equals corefinement's on curved, non-convex and off-centre particles",
          "[angularity][star]") {
  const Mesh star = translated(ellipsoid(1.2, 0.8, 0.6, 4), Eigen::Vector3d(0.3, 0.1, -0.2));
  const Eigen::Vector3d centre(0.3, 0.1, -0.2);
  const double vs = signed_volume(star);
  struct Case {
    std::string name;
    Mesh particle;
  };
  const std::vector<Case> cases = {
      // Nearly coincident surfaces (the Harkness–Zervos case): every face of each crosses the other.
      {"sphere around the star's centre", translated(icosphere(0.8, 4), centre)},
      {"offset icosphere", translated(icosphere(1.0, 3), Eigen::Vector3d(0.7, 0.2, -0.1))},
      // Not star-shaped about the centre, and the centre outside it (in the hole).
      {"torus through the centre", transformed(torus(0.9, 0.35, 48, 24), test::rotation(0.3, 0.5, 0.7), centre)},
      // Faces seen clockwise from the centre (negative tetrahedra) and a particle beside the centre.
      {"rounded box beside the centre", translated(rounded_box(1.5, 1.0, 0.8, 0.2, 4), Eigen::Vector3d(1.1, 0, 0))},
      {"star inside the particle", box(5, 5, 5, 2)},
      {"particle inside the star", translated(icosphere(0.2, 2), centre)},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const double exact = intersection_volume(c.particle, star);
    const double cones = star_intersection_volume(c.particle, star, centre);
    CHECK_THAT(cones, WithinAbs(exact, kAgreement * vs));
    // The prepared solid gives the same bits as the one-shot function.
    CHECK(StarShapedSolid(star, centre).intersection_volume(c.particle) == cones);
  }
}

TEST_CASE("star intersection volume of coincident surfaces: every face on a face of the star", "[angularity][star]") {
  // Every face of the particle lies on a face of the star, so the side of g's plane that each vertex is
  // on is rounding noise: splitting both ways once counted 52 faces of 20,480 up to 1.8 times
  // (angularity −1.2e-3 for a particle equal to its meshed ellipsoid).
  for (const int level : {3, 5}) {
    INFO("level " << level);
    const Mesh s = icosphere(1, level);
    CHECK_THAT(star_intersection_volume(s, s, Eigen::Vector3d::Zero()), WithinRel(signed_volume(s), 1e-13));
    HarknessZervosOptions o;
    o.ellipsoid_subdivisions = level;
    o.fitted = Ellipsoid{};
    o.fitted->semi_axes = Eigen::Vector3d(1, 1, 1);
    const HarknessZervosAngularity h = harkness_zervos_angularity(s, o);
    CHECK(h.method == OverlapMethod::Cones);
    CHECK_THAT(h.angularity, WithinAbs(0, 1e-13));
  }
}

TEST_CASE("star intersection volume: the same bits on one and four threads", "[angularity][star]") {
  const Mesh star = ellipsoid(1.2, 0.8, 0.6, 5);
  const Mesh particle =
      transformed(ellipsoid(1.1, 0.9, 0.55, 5), test::rotation(0.2, 0.1, 0.3), Eigen::Vector3d::Zero());
  double serial = 0, parallel = 0;
  {
    const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    serial = star_intersection_volume(particle, star, Eigen::Vector3d::Zero());
  }
  {
    const tbb::global_control four(tbb::global_control::max_allowed_parallelism, 4);
    parallel = star_intersection_volume(particle, star, Eigen::Vector3d::Zero());
  }
  CHECK(serial == parallel);
  CHECK_THAT(serial, WithinAbs(intersection_volume(particle, star), kAgreement * signed_volume(star)));
}

TEST_CASE("star-shapedness: the check and the errors", "[angularity][star]") {
  const Mesh sphere = icosphere(1, 3);
  CHECK(is_star_shaped_about(sphere, Eigen::Vector3d::Zero()));
  CHECK(is_star_shaped_about(sphere, Eigen::Vector3d(0.5, 0.3, 0)));
  CHECK_FALSE(is_star_shaped_about(sphere, Eigen::Vector3d(1.5, 0, 0)));          // centre outside
  CHECK_FALSE(is_star_shaped_about(inside_out(sphere), Eigen::Vector3d::Zero())); // clockwise faces
  CHECK_FALSE(is_star_shaped_about(torus(2, 0.5, 24, 12), Eigen::Vector3d::Zero()));
  CHECK_FALSE(is_star_shaped_about(torus(2, 0.5, 24, 12), Eigen::Vector3d(2, 0, 0))); // inside the tube
  Mesh open = sphere;
  open.F.conservativeResize(open.F.rows() - 1, 3);
  CHECK_FALSE(is_star_shaped_about(open, Eigen::Vector3d::Zero()));
  // Two copies of the sphere wind twice around the centre: every face is counter-clockwise, yet each
  // ray leaves twice.
  Mesh twice = sphere;
  twice.F.conservativeResize(2 * sphere.F.rows(), 3);
  twice.F.bottomRows(sphere.F.rows()) = sphere.F;
  CHECK_FALSE(is_star_shaped_about(twice, Eigen::Vector3d::Zero()));
  CHECK_THROWS_AS(is_star_shaped_about(Mesh{}, Eigen::Vector3d::Zero()), InvalidInputError);
  CHECK_THROWS_AS(is_star_shaped_about(sphere, Eigen::Vector3d(NAN, 0, 0)), InvalidInputError);

  CHECK_THROWS_AS(star_intersection_volume(sphere, torus(2, 0.5, 24, 12), Eigen::Vector3d::Zero()), InvalidInputError);
  CHECK_THROWS_AS(StarShapedSolid(sphere, Eigen::Vector3d(1.5, 0, 0)), InvalidInputError);
  CHECK_THROWS_AS(star_intersection_volume(open, sphere, Eigen::Vector3d::Zero()), TopologyError);
  CHECK_THROWS_AS(star_intersection_volume(inside_out(sphere), sphere, Eigen::Vector3d::Zero()), TopologyError);
  CHECK_THROWS_AS(StarShapedSolid(sphere, Eigen::Vector3d::Zero()).intersection_volume(open), TopologyError);
}

TEST_CASE("Harkness-Zervos by signed cones equals corefinement and says which method ran", "[angularity][star]") {
  struct Case {
    std::string name;
    Mesh mesh;
    EllipsoidMethod ellipsoid;
  };
  const std::vector<Case> cases = {
      {"sphere", icosphere(1, 4), EllipsoidMethod::Inertia},
      {"rotated ellipsoid",
       transformed(ellipsoid(2, 1.5, 1, 4), test::rotation(0.4, 1.1, -0.3), Eigen::Vector3d(1, 2, 3)),
       EllipsoidMethod::Inertia},
      {"rounded box, lsq", rounded_box(2.4, 2.2, 2, 0.3, 6), EllipsoidMethod::Lsq},
      {"box, mvee (the particle inside the ellipsoid)", box(2, 1.5, 1, 3), EllipsoidMethod::Mvee},
      {"torus (not star-shaped)", torus(2, 0.7, 40, 20), EllipsoidMethod::Inertia},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    HarknessZervosOptions o;
    o.ellipsoid.method = c.ellipsoid;
    o.ellipsoid_subdivisions = 4;
    const HarknessZervosAngularity cones = harkness_zervos_angularity(c.mesh, o);
    o.method = OverlapMethod::Corefinement;
    const HarknessZervosAngularity exact = harkness_zervos_angularity(c.mesh, o);
    CHECK(cones.method == OverlapMethod::Cones);
    CHECK(exact.method == OverlapMethod::Corefinement);
    CHECK(cones.ellipsoid_volume == exact.ellipsoid_volume);
    CHECK_THAT(cones.overlap_volume, WithinAbs(exact.overlap_volume, kAgreement * exact.ellipsoid_volume));
    CHECK_THAT(cones.angularity, WithinAbs(exact.angularity, kAgreement));
  }
  // An ellipsoid with a zero semi-axis has no inverse map: cones falls back to corefinement, which
  // refuses the flat ellipsoid mesh (its mesh b) as it did before cones existed.
  HarknessZervosOptions flat;
  Ellipsoid e;
  e.semi_axes = Eigen::Vector3d(1, 1, 0);
  flat.fitted = e;
  try {
    harkness_zervos_angularity(icosphere(1, 2), flat);
    FAIL("a flat ellipsoid was accepted");
  } catch (const InvalidInputError& err) {
    CHECK(std::string(err.what()).find("intersection_volume (mesh b)") == 0);
  }
  CHECK(overlap_method_from_string(to_string(OverlapMethod::Corefinement)) == OverlapMethod::Corefinement);
  CHECK(overlap_method_from_string("cones") == OverlapMethod::Cones);
  CHECK_THROWS_AS(overlap_method_from_string("voxels"), InvalidInputError);
  // Both methods refuse an open particle with corefinement's message.
  Mesh open = icosphere(1, 2);
  open.F.conservativeResize(open.F.rows() - 1, 3);
  for (const OverlapMethod m : {OverlapMethod::Cones, OverlapMethod::Corefinement}) {
    HarknessZervosOptions o;
    o.method = m;
    o.fitted = Ellipsoid{};
    o.fitted->semi_axes = Eigen::Vector3d(1, 1, 1);
    try {
      harkness_zervos_angularity(open, o);
      FAIL("an open particle was accepted");
    } catch (const TopologyError& err) {
      CHECK(std::string(err.what()).find("intersection_volume (mesh a): not a closed manifold") == 0);
    }
  }
}

TEST_CASE("jet curvature: the same bits for one and several threads, and the lowest failing vertex reported",
          "[curvature][star]") {
  const Mesh m = transformed(ellipsoid(2, 1.5, 1, 4), test::rotation(0.3, 0.2, 0.1), Eigen::Vector3d(1, 2, 3));
  Curvature one, several;
  {
    const tbb::global_control g(tbb::global_control::max_allowed_parallelism, 1);
    one = compute_curvature(m);
  }
  {
    const tbb::global_control g(tbb::global_control::max_allowed_parallelism, 4);
    several = compute_curvature(m);
  }
  CHECK(one.H == several.H);
  CHECK(one.K == several.K);
  CHECK(one.k1 == several.k1);
  CHECK(one.k2 == several.k2);
  CHECK(one.normal == several.normal);
  CHECK(one.d1 == several.d1);
  // The fitted monomials are running products now, not std::pow: the closed form still holds to the
  // accuracy the ellipsoid test of curvature_test.cpp states at this resolution (5,120 faces).
  double worst = 0;
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
    const Eigen::Vector3d p =
        test::rotation(0.3, 0.2, 0.1).transpose() * (m.V.row(i).transpose() - Eigen::Vector3d(1, 2, 3));
    const test::ExactCurvature e = test::ellipsoid_curvature(2, 1.5, 1, p);
    worst = std::max(worst, std::abs(one.H(i) - e.H) / e.H);
  }
  CHECK(worst < 2.5e-3);
  // Four vertices cannot determine a jet at any of them: the error names vertex 0 with any thread count.
  const Mesh tet = platonic(Platonic::Tetrahedron);
  for (const int threads : {1, 4}) {
    const tbb::global_control g(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    try {
      compute_curvature(tet);
      FAIL("the tetrahedron's jet was accepted");
    } catch (const SolverError& err) {
      CHECK(std::string(err.what()).find("jet fit at vertex 0:") == 0);
    }
  }
}
