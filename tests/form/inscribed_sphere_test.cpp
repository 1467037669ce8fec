// Maximal inscribed sphere: exact Chebyshev LP for cubes, boxes and Platonic solids (SHAPE's voxel
// method gave 0.51 for the unit cube), ellipsoids under random poses within the tessellation gap,
// the thesis torus by the Delaunay bound and the distance field, rotated fine tessellations by the LP, SHAPE's Dodecahedron, and error paths.
#include "form/test_solids.h"

#include <grainshape/core/exceptions.h>
#include <grainshape/core/io.h>
#include <grainshape/core/primitives.h>
#include <grainshape/form/inscribed_sphere.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <utility>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

using namespace grainshape;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

InscribedSphere inscribed(const Mesh& m, InscribedMethod method = InscribedMethod::Auto, int voxels = 64) {
  InscribedOptions o;
  o.method = method;
  o.voxels_along_longest = voxels;
  return maximal_inscribed_sphere(m, o);
}

} // namespace

TEST_CASE("method names", "[inscribed_sphere]") {
  REQUIRE(to_string(InscribedMethod::Auto) == "auto");
  REQUIRE(to_string(InscribedMethod::ChebyshevLp) == "chebyshev_lp");
  REQUIRE(to_string(InscribedMethod::DistanceField) == "distance_field");
}

TEST_CASE("unit cube: 0.5 to 1e-9 by the exact LP (auto picks it)", "[inscribed_sphere]") {
  for (int n : {1, 4}) {
    const InscribedSphere s = inscribed(box(1, 1, 1, n));
    REQUIRE(s.method == InscribedMethod::ChebyshevLp);
    REQUIRE_THAT(s.sphere.radius, WithinAbs(0.5, 1e-9));
    REQUIRE(s.sphere.center.norm() < 1e-9);
  }
  std::mt19937_64 rng(5);
  const test::Pose pose = test::random_pose(rng);
  const InscribedSphere s = inscribed(test::posed(box(1, 1, 1, 2), pose), InscribedMethod::ChebyshevLp);
  REQUIRE_THAT(s.sphere.radius, WithinAbs(0.5, 1e-9));
  REQUIRE((s.sphere.center - pose.t).norm() < 1e-9);
}

TEST_CASE("box a×b×c: radius c/2", "[inscribed_sphere]") {
  REQUIRE_THAT(inscribed(box(3, 2, 1, 2)).sphere.radius, WithinAbs(0.5, 1e-12));
  REQUIRE_THAT(inscribed(box(2, 0.8, 1.5, 3)).sphere.radius, WithinAbs(0.4, 1e-12));
  std::mt19937_64 rng(6);
  REQUIRE_THAT(inscribed(test::posed(box(5, 4, 0.3, 1), test::random_pose(rng))).sphere.radius,
               WithinAbs(0.15, 1e-9));
}

TEST_CASE("Platonic solids: inradius/circumradius in closed form (coplanar facets merged)", "[inscribed_sphere]") {
  const double ico_dodeca = std::sqrt((5 + 2 * std::sqrt(5.0)) / 15);
  const std::pair<Platonic, double> cases[] = {{Platonic::Tetrahedron, 1.0 / 3},
                                               {Platonic::Cube, 1 / std::sqrt(3.0)},
                                               {Platonic::Octahedron, 1 / std::sqrt(3.0)},
                                               {Platonic::Dodecahedron, ico_dodeca},
                                               {Platonic::Icosahedron, ico_dodeca}};
  for (const auto& [solid, ratio] : cases) {
    CAPTURE(static_cast<int>(solid));
    const InscribedSphere s = inscribed(platonic(solid));
    REQUIRE(s.method == InscribedMethod::ChebyshevLp);
    REQUIRE_THAT(s.sphere.radius, WithinRel(ratio, 1e-12));
    REQUIRE(s.sphere.center.norm() < 1e-12);
  }
}

TEST_CASE("ellipsoids under random poses: radius c within the tessellation gap", "[inscribed_sphere]") {
  std::mt19937_64 rng(13);
  for (const Eigen::Vector3d& abc : {Eigen::Vector3d(3, 2, 1), Eigen::Vector3d(1.5, 0.6, 2)}) {
    const Mesh local = ellipsoid(abc.x(), abc.y(), abc.z(), 4);
    const double gap = test::ellipsoid_tessellation_gap(local, abc.x(), abc.y(), abc.z());
    const test::Pose pose = test::random_pose(rng);
    const Mesh m = test::posed(local, pose);
    const double c = abc.minCoeff();
    const InscribedSphere lp = inscribed(m);
    CAPTURE(abc.transpose(), gap, lp.sphere.radius);
    REQUIRE(lp.method == InscribedMethod::ChebyshevLp);
    REQUIRE(lp.sphere.radius <= c);
    REQUIRE(lp.sphere.radius >= c - gap);
    REQUIRE((lp.sphere.center - pose.t).norm() < 2 * gap);
    // The distance field finds the same sphere on a convex particle.
    const InscribedSphere df = inscribed(m, InscribedMethod::DistanceField, 24);
    REQUIRE(df.method == InscribedMethod::DistanceField);
    REQUIRE_THAT(df.sphere.radius, WithinRel(lp.sphere.radius, 1e-6));
  }
}

TEST_CASE("distance field on the unit cube agrees with the LP", "[inscribed_sphere]") {
  const InscribedSphere df = inscribed(box(1, 1, 1, 2), InscribedMethod::DistanceField, 16);
  REQUIRE_THAT(df.sphere.radius, WithinAbs(0.5, 1e-7));
}

TEST_CASE("thesis torus(3, 1, 300, 100): tube radius 1 by the Delaunay bound and the distance field", "[inscribed_sphere]") {
  const Mesh t = torus(3, 1, 300, 100);
  const auto method = GENERATE(InscribedMethod::Auto, InscribedMethod::DistanceField);
  const InscribedSphere s = inscribed(t, method);
  REQUIRE(s.method == (method == InscribedMethod::Auto ? InscribedMethod::DelaunayBound : InscribedMethod::DistanceField));
  // The inscribed tube's polygonal cross-section and the inner chords sink the surface by at most the
  // sagittas r(1 − cos(π/nv)) + (R + r)(1 − cos(π/nu)) ≈ 7.1e-4.
  const double sagitta = (1 - std::cos(std::numbers::pi / 100)) + 4 * (1 - std::cos(std::numbers::pi / 300));
  CAPTURE(s.sphere.radius, sagitta);
  REQUIRE(s.sphere.radius <= 1);
  REQUIRE(s.sphere.radius >= 1 - sagitta);
  const Eigen::Vector3d& p = s.sphere.center;
  REQUIRE_THAT(std::hypot(p.x(), p.y()), WithinAbs(3.0, sagitta));
  REQUIRE_THAT(p.z(), WithinAbs(0.0, sagitta));
  if (s.method == InscribedMethod::DelaunayBound) {
    // The certificate brackets the tessellated tube's true radius, which lies in [1 − sagitta, 1].
    REQUIRE(s.upper_bound >= 1 - sagitta);
    REQUIRE(s.upper_bound >= s.sphere.radius);
    REQUIRE(s.upper_bound <= s.sphere.radius * (1 + 1e-4) + 1e-10);
  }
}

TEST_CASE("SHAPE Dodecahedron.stl: exact 0.4253 (SHAPE's EDT: 0.4272)", "[inscribed_sphere]") {
  const std::string path = std::string(GRAINSHAPE_SHARED_DATA_DIR) + "/shape/Dodecahedron.stl";
  if (!std::filesystem::exists(path)) {
    WARN("skipped: " << path << " not present");
    return;
  }
  const Mesh m = read_mesh(path);
  const InscribedSphere s = inscribed(m, InscribedMethod::ChebyshevLp);
  // Circumradius 0.535233 (SHAPE's bounding sphere) × √((5 + 2√5)/15).
  const double expected = 0.535233 * std::sqrt((5 + 2 * std::sqrt(5.0)) / 15);
  CAPTURE(s.sphere.radius, expected);
  REQUIRE_THAT(s.sphere.radius, WithinAbs(expected, 1e-6));
  REQUIRE_THAT(s.sphere.radius, WithinAbs(0.4253, 5e-5));
  const InscribedSphere a = inscribed(m);
  // The float32 file is convex to rounding: auto must recognise that and take the exact LP.
  REQUIRE(a.method == InscribedMethod::ChebyshevLp);
  REQUIRE_THAT(a.sphere.radius, WithinAbs(expected, 1e-6));
}

TEST_CASE("auto does not trust the hull when the surface cuts its ball", "[inscribed_sphere]") {
  // A unit cube with a thin slab-shaped cavity (0.02 × 0.6 × 0.6) at its centre: the hull is the cube,
  // whose Chebyshev ball (r = 0.5 at the centre) is cut by the cavity. Auto must notice and fall back.
  Mesh outer = box(1, 1, 1, 2);
  Mesh cavity = box(0.02, 0.6, 0.6, 1);
  cavity.F.col(1).swap(cavity.F.col(2)); // inward: a cavity
  Mesh m;
  m.V.resize(outer.V.rows() + cavity.V.rows(), 3);
  m.V << outer.V, cavity.V;
  m.F.resize(outer.F.rows() + cavity.F.rows(), 3);
  m.F << outer.F, (cavity.F.array() + static_cast<int>(outer.V.rows())).matrix();
  const InscribedSphere a = inscribed(m);
  REQUIRE(a.method == InscribedMethod::DelaunayBound);
  // The best ball sits in the slab between the cavity (x = ±0.01) and a cube face (x = ±0.5):
  // r = (0.5 − 0.01)/2 = 0.245; nothing around the cavity's rim is larger (it is at most 0.5 − |y| ≤ 0.2
  // there). The certificate must bracket it.
  CAPTURE(a.sphere.radius, a.upper_bound);
  REQUIRE_THAT(a.sphere.radius, WithinAbs(0.245, 1e-9));
  REQUIRE(a.upper_bound >= 0.245);
  REQUIRE(a.upper_bound <= 0.245 * 1.01);
}

TEST_CASE("inscribed sphere: empty, non-finite, open and inward meshes throw", "[inscribed_sphere]") {
  REQUIRE_THROWS_AS(inscribed(Mesh{}), InvalidInputError);
  Mesh nan = box(1, 1, 1, 1);
  nan.V(2, 0) = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_AS(inscribed(nan), InvalidInputError);
  Mesh open = box(1, 1, 1, 2);
  open.F.conservativeResize(open.F.rows() - 1, 3);
  for (InscribedMethod m : {InscribedMethod::Auto, InscribedMethod::ChebyshevLp, InscribedMethod::DistanceField})
    REQUIRE_THROWS_AS(inscribed(open, m), TopologyError);
  REQUIRE_THROWS_AS(inscribed(test::reversed(box(1, 1, 1, 2))), TopologyError);
  REQUIRE_THROWS_AS(inscribed(test::flat_sheet(4, true)), TopologyError);
  REQUIRE_THROWS_AS(inscribed(box(1, 1, 1, 1), InscribedMethod::DistanceField, 2), InvalidInputError);
}

TEST_CASE("Chebyshev LP: analytic solids, rotated, at several resolutions, never fail", "[inscribed_sphere]") {
  // Rotated, finely tessellated flat faces yield hull triangles whose corners are collinear in double;
  // their zero normal once became the constraint 0·x + r ≤ 0 ("the hull has no interior"). Truth: a
  // 2 × 1 × 0.5 box has r = 0.25; a prism over a regular n-gon of circumradius 1 and height 2 has
  // r = cos(π/n); a centrally symmetric convex polyhedron (icosphere, ellipsoid) the smallest distance
  // from its centre to a face plane.
  auto face_plane_inradius = [](const Mesh& m) {
    double r = 1e300;
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
      const Eigen::Vector3d a = m.V.row(m.F(f, 0)).transpose(), b = m.V.row(m.F(f, 1)).transpose(),
                            c = m.V.row(m.F(f, 2)).transpose();
      r = std::min(r, std::abs((b - a).cross(c - a).normalized().dot(a)));
    }
    return r;
  };
  struct Case {
    Mesh mesh;
    double radius;
  };
  std::vector<Case> cases;
  for (int n : {1, 8, 32}) cases.push_back({box(2, 1, 0.5, n), 0.25});
  for (int n : {64, 256}) cases.push_back({cylinder(1, 2, n, 8), std::cos(std::numbers::pi / n)});
  for (int s : {2, 4}) {
    const Mesh m = icosphere(1, s);
    cases.push_back({m, face_plane_inradius(m)});
  }
  const Mesh e = ellipsoid(3, 2, 1, 3);
  cases.push_back({e, face_plane_inradius(e)});
  std::mt19937_64 rng(3);
  for (const Case& c : cases)
    for (int k = 0; k < 5; ++k) {
      const Mesh m = k == 0 ? c.mesh : test::posed(c.mesh, {test::random_rotation(rng), Eigen::Vector3d::Zero()});
      InscribedSphere s;
      CAPTURE(m.F.rows(), k, c.radius);
      REQUIRE_NOTHROW(s = inscribed(m, InscribedMethod::ChebyshevLp));
      REQUIRE_THAT(s.sphere.radius, WithinRel(c.radius, 1e-12));
      REQUIRE(s.upper_bound == s.sphere.radius);
    }
}
