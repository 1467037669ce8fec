#include "grainshape/core/exceptions.h"
#include "grainshape/core/mass_properties.h"
#include "grainshape/core/primitives.h"
#include "grainshape/export/yade_levelset.h"
#include "test_common.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

using namespace grainshape;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("yade_levelset_grid_properties: YADE's voxel rule on a cube, counted by hand", "[export][yade][levelset]") {
  // Cube [-1, 1]³ at h = 0.3: the grid (centred, 2 cells of padding) has points at −1.65 + 0.3 i, six of
  // them inside per axis (±0.15, ±0.45, ±0.75). Without smearing a voxel counts when its lowest corner is
  // inside and sits at its centre, the corner + h/2: 6³ voxels of h³, centred at (h/2)(1, 1, 1).
  SignedDistanceGridOptions o;
  o.spacing = 0.3;
  const SignedDistanceGrid g = signed_distance_grid(box(2, 2, 2), o);
  REQUIRE(g.size[0] == 12);
  CHECK_THAT(g.origin(0), WithinAbs(-1.65, 1e-12));
  const LevelSetGridProperties p = yade_levelset_grid_properties(g, -1);
  const double h3 = 0.027;
  CHECK_THAT(p.volume, WithinRel(216 * h3, 1e-12));
  for (int a = 0; a < 3; ++a) CHECK_THAT(p.centroid(a), WithinAbs(0.15, 1e-12));
  // Σ over the 6 positions of (x − x̄)² = 2 (0.15² + 0.45² + 0.75²) = 1.575; I_xx = h³ · 36 · (Σy² + Σz²).
  for (int a = 0; a < 3; ++a) CHECK_THAT(p.inertia(a, a), WithinRel(h3 * 36 * 2 * 1.575, 1e-12));
  CHECK_THAT(p.inertia(0, 1), WithinAbs(0.0, 1e-12));
  // With YADE's default smearing a curved grain's grid values approach the mesh's within the tolerances
  // of the engine tests (validation/levelset_convergence.cpp): 2 (h/d_eq)² for V, 4 (h/d_eq)² for moments.
  // (Faces lying on grid planes, as this cube's at h = 0.02, are a first-order case: +3e-4 in V there.)
  const Mesh e = ellipsoid(1, 0.6, 0.4, 4);
  const MassProperties mp = mass_properties(e);
  const double d_eq = std::cbrt(6 * mp.volume / std::numbers::pi);
  o.spacing = d_eq / 30;
  const LevelSetGridProperties fine = yade_levelset_grid_properties(signed_distance_grid(e, o), 1.5);
  const double q = 1.0 / (30 * 30);
  CHECK_THAT(fine.volume, WithinRel(mp.volume, 2 * q));
  for (int a = 0; a < 3; ++a) CHECK_THAT(fine.inertia(a, a), WithinRel(mp.principal_moments(a), 4 * q));
  for (int a = 0; a < 3; ++a) CHECK_THAT(fine.centroid(a), WithinAbs(o.spacing / 2, 0.05 * o.spacing));
  SignedDistanceGrid flat = g;
  flat.size[0] = 1;
  REQUIRE_THROWS_AS(yade_levelset_grid_properties(flat), InvalidInputError);
  SignedDistanceGrid empty = g;
  for (double& v : empty.values) v = 1;
  REQUIRE_THROWS_AS(yade_levelset_grid_properties(empty), InvalidInputError);
}

TEST_CASE("write_yade_levelset: principal frame, mesh mass properties, grid file round trip",
          "[export][yade][levelset]") {
  const std::string dir = test::scratch("yade_levelset");
  ExportOptions eo = test::si(2650);
  eo.input_unit = LengthUnit::Millimetre;
  YadeLevelSetOptions lo;
  lo.grid.cells_per_d_eq = 8;
  const std::string path = dir + "/box_yade_levelset.py";
  const ExportReport r = write_yade_levelset({test::particle(test::rotated_box(), "box")}, path, eo, lo);
  REQUIRE(r.files.size() == 2);
  CHECK(r.files[0] == path);
  CHECK(r.files[1] == dir + "/box_yade_levelset.lsgrid");
  CHECK(yade_levelset_grid_path(path) == r.files[1]);
  CHECK(r.warnings.empty());
  // 2 × 1 × 3 mm box: V = 6e-9 m³, principal moments m(b² + c²)/12 ascending, pose back to (5, −3, 2) mm.
  const double m = 2650 * 6e-9;
  REQUIRE(r.particles.size() == 1);
  CHECK_THAT(r.particles[0].volume, WithinRel(6e-9, 1e-12));
  CHECK_THAT(r.particles[0].mass, WithinRel(m, 1e-12));
  CHECK_THAT(r.particles[0].principal_moments(0), WithinRel(m * (4 + 1) * 1e-6 / 12, 1e-12));
  CHECK_THAT(r.particles[0].principal_moments(2), WithinRel(m * (4 + 9) * 1e-6 / 12, 1e-12));
  CHECK_THAT((r.particles[0].pose.translation - Eigen::Vector3d(5e-3, -3e-3, 2e-3)).norm(), WithinAbs(0, 1e-15));

  const auto grains = read_yade_levelset(path);
  REQUIRE(grains.size() == 1);
  const YadeLevelSetGrain& g = grains[0];
  CHECK(g.name == "grain");
  CHECK(g.nodes_path == 2);
  CHECK(g.smear_coeff == 1.5);
  CHECK_THAT(g.grid.spacing, WithinRel(std::cbrt(6 * 6e-9 / std::numbers::pi) / 8, 1e-12));
  CHECK(static_cast<Eigen::Index>(g.grid.values.size()) == r.particles[0].elements);
  // The written frame: the box's principal frame (extents 1, 2, 3 mm along x, y, z is the ascending-moment
  // order 3, 2, 1 — the longest axis has the smallest moment), at its centroid: φ(0) = −0.5 mm.
  CHECK_THAT(interpolate(g.grid, Eigen::Vector3d::Zero()), WithinAbs(-0.5e-3, 1e-12));
  const double thickness_x = 1.5e-3; // half of the 3 mm side along the smallest-moment axis
  CHECK_THAT(interpolate(g.grid, Eigen::Vector3d(thickness_x + g.grid.spacing, 0, 0)),
             WithinAbs(g.grid.spacing, 1e-12));
  CHECK((g.pose.rotation - r.particles[0].pose.rotation).norm() < 1e-15);
  CHECK(g.mass == r.particles[0].mass);
  CHECK(g.principal_moments == r.particles[0].principal_moments);
  // Automatic surface nodes: ⌈A / h²⌉ (A = 22 mm²), at least 102.
  CHECK(g.surface_nodes == static_cast<int>(std::max(102.0, std::ceil(22e-6 / (g.grid.spacing * g.grid.spacing)))));
  // The values round-trip exactly (17 significant digits) and equal a fresh grid of the same mesh.
  const auto again = yade_levelset_grains({test::particle(test::rotated_box(), "box")}, eo, lo);
  CHECK(again[0].grid.values == g.grid.values);
  CHECK(again[0].grid.origin == g.grid.origin);

  // Deterministic bytes; the loader builds the bodies with utils.levelSetBody.
  const std::string script = test::slurp(path), grid = test::slurp(r.files[1]);
  write_yade_levelset({test::particle(test::rotated_box(), "box")}, path, eo, lo);
  CHECK(test::slurp(path) == script);
  CHECK(test::slurp(r.files[1]) == grid);
  CHECK(script.find("utils.levelSetBody(grid=grid, distField=t['distField']") != std::string::npos);
  CHECK(script.find("grainshape_grid_file = 'box_yade_levelset.lsgrid'") != std::string::npos);
}

TEST_CASE("write_yade_levelset: surface node counts, warnings and bad input", "[export][yade][levelset]") {
  const std::string dir = test::scratch("yade_levelset_bad");
  const ExportOptions eo = test::si(2650);
  YadeLevelSetOptions lo;
  lo.grid.cells_per_d_eq = 6;
  lo.nodes_path = 1; // rectangular partition: k² + 2 nodes
  const auto g1 = yade_levelset_grains({test::particle(box(1, 1, 1))}, eo, lo);
  const int k = static_cast<int>(std::lround(std::sqrt(g1[0].surface_nodes - 2.0)));
  CHECK(k * k + 2 == g1[0].surface_nodes);
  CHECK(g1[0].surface_nodes >= 102);
  lo.surface_nodes = 101; // 99 + 2 is not k² + 2
  REQUIRE_THROWS_AS(yade_levelset_grains({test::particle(box(1, 1, 1))}, eo, lo), InvalidInputError);
  lo.surface_nodes = 83; // 81 + 2
  CHECK(yade_levelset_grains({test::particle(box(1, 1, 1))}, eo, lo)[0].surface_nodes == 83);
  lo = {};
  lo.grid.cells_per_d_eq = 6;
  lo.nodes_path = 3;
  REQUIRE_THROWS_AS(yade_levelset_grains({test::particle(box(1, 1, 1))}, eo, lo), InvalidInputError);
  lo.nodes_path = 2;
  lo.surface_nodes = 2;
  REQUIRE_THROWS_AS(yade_levelset_grains({test::particle(box(1, 1, 1))}, eo, lo), InvalidInputError);
  lo.surface_nodes = 0;
  // A torus's centroid is in its hole, where YADE's rays start: warned.
  std::vector<std::string> warnings;
  yade_levelset_grains({test::particle(torus(3, 1, 32, 16))}, eo, lo, &warnings);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("centroid is outside") != std::string::npos);
  REQUIRE_THROWS_AS(write_yade_levelset({}, dir + "/x.py", eo, lo), InvalidInputError);
  Mesh open = box(1, 1, 1);
  open.F.conservativeResize(open.F.rows() - 1, 3);
  REQUIRE_THROWS_AS(write_yade_levelset({test::particle(open)}, dir + "/x.py", eo, lo), TopologyError);
  ExportOptions no_density = eo;
  no_density.density = std::nan("");
  REQUIRE_THROWS_AS(write_yade_levelset({test::particle(box(1, 1, 1))}, dir + "/x.py", no_density, lo),
                    InvalidInputError);
  // A damaged grid file: IOError naming it.
  write_yade_levelset({test::particle(box(1, 1, 1))}, dir + "/ok.py", eo, lo);
  std::string text = test::slurp(dir + "/ok.lsgrid");
  text.replace(text.find("end\n"), 4, "");
  { std::ofstream(dir + "/cut.lsgrid") << text; }
  REQUIRE_THROWS_AS(read_yade_levelset(dir + "/cut.py"), IOError);
  { std::ofstream(dir + "/junk.lsgrid") << "grain g\nsize 2 2\n"; }
  REQUIRE_THROWS_AS(read_yade_levelset(dir + "/junk.py"), IOError);
}
