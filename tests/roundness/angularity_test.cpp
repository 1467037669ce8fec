#include "roundness/test_shapes.h"

#include <grainshape/core/exceptions.h>
#include <grainshape/core/primitives.h>
#include <grainshape/core/transforms.h>
#include <grainshape/roundness/angularity.h>
#include <grainshape/roundness/curvature_io.h>

#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace grainshape;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("Kong-Fonseca angularity of rounded boxes is the analytic sharp-area fraction", "[angularity]") {
  // R_in = 1: edges (H = 1/2ρ) are sharper than the sphere when ρ < 1/2, corners (H = 1/ρ) always.
  const double lx = 2.4, ly = 2.2, lz = 2;
  for (const double rho : {0.3, 0.7})
    for (const int n : {48, 72}) {
      const Mesh m = transformed(test::projected_rounded_box(lx, ly, lz, rho, n), test::rotation(0.4, 0.2 * n, rho),
                                 Eigen::Vector3d::Zero());
      const test::RoundedBoxAreas A = test::rounded_box_areas(lx, ly, lz, rho);
      const double exact = (rho < 0.5 ? A.edges + A.corners : A.corners) / A.total;
      const double kf = kong_fonseca_angularity(m, compute_curvature(m), 1.0);
      std::printf("kong-fonseca rho %.2f n %d: %.4f (exact %.4f)\n", rho, n, kf, exact);
      INFO("rho " << rho << " n " << n);
      CHECK_THAT(kf, WithinRel(exact, 0.05));
    }
}

TEST_CASE("Kong-Fonseca angularity of a sphere is 0", "[angularity]") {
  const Mesh m = icosphere(1, 4);
  CHECK(kong_fonseca_angularity(m, compute_curvature(m), 1.0) == 0);
  CHECK_THROWS_AS(kong_fonseca_angularity(m, compute_curvature(m), 0.0), InvalidInputError);
}

TEST_CASE("intersection volume by corefinement is exact on boxes", "[angularity]") {
  const Mesh a = box(1, 1, 1);
  CHECK_THAT(intersection_volume(a, translated(a, Eigen::Vector3d(0.5, 0, 0))), WithinRel(0.5, 1e-12));
  CHECK_THAT(intersection_volume(a, translated(a, Eigen::Vector3d(0.5, 0.25, -0.5))), WithinRel(0.5 * 0.75 * 0.5, 1e-12));
  // A unit square and the same turned 45°: a regular octagon of area 2(√2 − 1).
  const Mesh turned = transformed(box(1, 1, 2), test::rotation(M_PI / 4, 0, 0), Eigen::Vector3d::Zero());
  CHECK_THAT(intersection_volume(a, turned), WithinRel(2 * (std::sqrt(2.0) - 1), 1e-12));
  CHECK(intersection_volume(a, translated(a, Eigen::Vector3d(3, 0, 0))) == 0);
  Mesh open = a;
  open.F.conservativeResize(11, 3);
  CHECK_THROWS_AS(intersection_volume(open, a), TopologyError);
  Mesh inward = a;
  inward.F.col(1).swap(inward.F.col(2));
  CHECK_THROWS_AS(intersection_volume(inward, a), TopologyError);
}

TEST_CASE("intersection volume does not depend on the order of faces or of their vertices", "[angularity]") {
  // The corefined intersection's face order follows the inputs' order (and CGAL's hash maps); the volume
  // is summed in a canonical order, so permuting the faces and rotating each face's vertex list gives the
  // same bits. Icospheres make a curved, many-faced intersection where summation order shows.
  const Mesh a = icosphere(1.0, 3);
  const Mesh b = translated(ellipsoid(1.2, 0.8, 0.6, 3), Eigen::Vector3d(0.7, 0.2, -0.1));
  const double v = intersection_volume(a, b);
  CHECK(v > 0);
  Mesh p = a;
  const Eigen::Index n = p.F.rows();
  for (Eigen::Index f = 0; f < n; ++f) {
    const Eigen::Index g = (f * 37 + 11) % n; // a permutation: gcd(37, n) = 1 for n = 1280
    p.F.row(f) = a.F.row(g);
    if (f % 3 == 1) p.F.row(f) = Eigen::RowVector3i(a.F(g, 1), a.F(g, 2), a.F(g, 0));
  }
  REQUIRE(n == 1280);
  CHECK(intersection_volume(p, b) == v);
  CHECK(intersection_volume(b, p) == intersection_volume(b, a));
}

TEST_CASE("Harkness-Zervos angularity: ~0 for a sphere and an ellipsoid, larger for sharper boxes", "[angularity]") {
  // Nearly coincident surfaces are the costly case for corefinement: keep these meshes small.
  HarknessZervosOptions small;
  small.ellipsoid_subdivisions = 4;
  const HarknessZervosAngularity s = harkness_zervos_angularity(icosphere(1, 3), small);
  CHECK_THAT(s.angularity, WithinAbs(0, 1e-2));
  const HarknessZervosAngularity e = harkness_zervos_angularity(ellipsoid(2, 1.5, 1, 3), small);
  CHECK_THAT(e.angularity, WithinAbs(0, 1e-2));
  std::printf("harkness-zervos sphere %.2e, ellipsoid %.2e\n", s.angularity, e.angularity);
  double previous = 0;
  for (const double rho : {0.9, 0.5, 0.1}) {
    const HarknessZervosAngularity b = harkness_zervos_angularity(rounded_box(2.4, 2.2, 2, rho, 8));
    std::printf("harkness-zervos rounded box rho %.1f: %.4f\n", rho, b.angularity);
    CHECK(b.angularity > previous);
    CHECK(b.overlap_volume <= b.ellipsoid_volume);
    previous = b.angularity;
  }
  HarknessZervosOptions o;
  o.ellipsoid.method = EllipsoidMethod::Mvee; // the enclosing ellipsoid: the particle fills part of it
  const HarknessZervosAngularity mvee = harkness_zervos_angularity(box(2, 2, 2), o);
  CHECK_THAT(mvee.overlap_volume, WithinRel(8.0, 1e-6));
  CHECK_THAT(mvee.angularity, WithinRel(1 - 8.0 / (4.0 / 3 * M_PI * std::pow(std::sqrt(3.0), 3)), 0.01));
  o.ellipsoid_subdivisions = 9;
  CHECK_THROWS_AS(harkness_zervos_angularity(box(2, 2, 2), o), InvalidInputError);
}

TEST_CASE("curvature PLY and VTK output", "[curvature]") {
  const Mesh m = icosphere(1, 2);
  const Curvature c = compute_curvature(m);
  const auto dir = std::filesystem::temp_directory_path() / "grainshape_roundness_test";
  std::filesystem::create_directories(dir);
  const std::string ply = (dir / "c.ply").string(), vtk = (dir / "c.vtk").string();
  write_curvature(ply, m, c);
  write_curvature(vtk, m, c);
  std::ifstream in(ply, std::ios::binary);
  std::string header, line;
  while (std::getline(in, line) && line != "end_header") header += line + "\n";
  CHECK(header.find("element vertex 162") != std::string::npos);
  CHECK(header.find("property double k1") != std::string::npos);
  const auto body = std::filesystem::file_size(ply) - header.size() - std::string("end_header\n").size();
  CHECK(body == 162u * 17 * 8 + 320u * 13);
  std::ifstream v(vtk);
  std::getline(v, line);
  CHECK(line == "# vtk DataFile Version 3.0");
  CHECK_THROWS_AS(write_curvature((dir / "c.stl").string(), m, c), InvalidInputError);
  CHECK_THROWS_AS(write_curvature((dir / "no" / "such" / "c.ply").string(), m, c), IOError);
  CHECK_THROWS_AS(write_curvature(ply, icosphere(1, 1), c), InvalidInputError);
}
