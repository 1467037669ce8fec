#include "grainshape/imaging/label_surfaces.h"

#include "grainshape/core/checks.h"
#include "grainshape/core/exceptions.h"
#include "grainshape/core/mass_properties.h"
#include "imaging/test_images.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace grainshape;
using namespace grainshape::imaging;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

void require_valid_solid(const Mesh& m, bool self_intersections = false) {
  CheckOptions o;
  o.self_intersections = self_intersections;
  const MeshCheck c = check_mesh(m, o);
  CHECK(c.closed);
  CHECK(c.manifold);
  CHECK(c.oriented);
  CHECK(c.outward);
  CHECK(c.degenerate_faces == 0);
  CHECK(c.duplicate_vertices == 0);
  if (self_intersections) CHECK(c.self_intersecting_face_pairs == 0);
}

// These tests pin the staircase placement (edge midpoints); tests/imaging/smooth_surfaces_test.cpp
// covers the default, smooth one.
LabelSurface only_surface(const LabelImage& im, SurfaceMethod method = SurfaceMethod::Staircase) {
  LabelSurfaceOptions o;
  o.surface.method = method;
  LabelSurfaceResult r = label_surfaces(im, o);
  REQUIRE(r.surfaces.size() == 1);
  return std::move(r.surfaces[0]);
}

} // namespace

TEST_CASE("staircase: a single voxel gives a closed outward octahedron-like surface at the right place", "[imaging]") {
  LabelImage im;
  im.dims = {1, 1, 1};
  im.voxel_size = {0.5, 2.0, 3.0};
  im.origin = {10, 20, 30};
  im.labels = {7};
  const LabelSurface s = only_surface(im);
  CHECK(s.statistics.label == 7);
  CHECK(s.statistics.voxel_count == 1);
  CHECK(s.statistics.touches_border);
  require_valid_solid(s.mesh, true);
  // The surface is the 0.5 level set around the single centre: every vertex is half an edge away.
  const Eigen::Vector3d lo = s.mesh.V.colwise().minCoeff(), hi = s.mesh.V.colwise().maxCoeff();
  CHECK(lo.isApprox(Eigen::Vector3d(10 - 0.25, 20 - 1.0, 30 - 1.5)));
  CHECK(hi.isApprox(Eigen::Vector3d(10 + 0.25, 20 + 1.0, 30 + 1.5)));
  CHECK(s.mesh_volume > 0);
  CHECK_THAT(s.voxel_volume, WithinRel(3.0, 1e-15));
}

TEST_CASE("diagonal voxel contacts still give a manifold surface", "[imaging]") {
  // Voxels touching only along an edge or at a corner: cuberille meshes are non-manifold here.
  LabelImage im;
  im.dims = {3, 3, 3};
  im.labels.assign(27, 0);
  im.labels[im.index(0, 0, 0)] = 1;
  im.labels[im.index(1, 1, 0)] = 1; // edge contact with (0,0,0)
  im.labels[im.index(2, 2, 1)] = 1; // ... and (1,1,0)–(2,2,1) touch at a corner
  im.labels[im.index(0, 2, 2)] = 1; // isolated
  im.labels[im.index(2, 0, 2)] = 2;
  for (SurfaceMethod m : {SurfaceMethod::Staircase, SurfaceMethod::Smooth, SurfaceMethod::ThinPlate}) {
    LabelSurfaceOptions o;
    o.surface.method = m;
    const LabelSurfaceResult r = label_surfaces(im, o);
    REQUIRE(r.surfaces.size() == 2);
    for (const LabelSurface& s : r.surfaces) require_valid_solid(s.mesh, true);
  }
}

TEST_CASE("staircase: sphere volume converges to 4/3 pi r^3 as voxels shrink", "[imaging]") {
  const double exact = 4.0 / 3.0 * M_PI;
  double previous = 1;
  for (double h : {0.2, 0.1, 0.05}) {
    const LabelSurface s = only_surface(test::ellipsoid_image({1, 1, 1}, {h, h, h}));
    require_valid_solid(s.mesh, h > 0.15);
    const double err = std::abs(s.mesh_volume / exact - 1);
    INFO("h = " << h << ", mesh volume " << s.mesh_volume << ", voxel volume " << s.voxel_volume);
    CHECK(err < previous);
    CHECK(s.mesh_volume < exact); // the documented bias on convex shapes is negative
    CHECK_THAT(s.voxel_volume, WithinRel(exact, 3 * h));
    previous = err;
  }
  CHECK(previous < 0.01);
}

TEST_CASE("staircase: ellipsoid and box volumes converge, anisotropic voxels match isotropic ones", "[imaging]") {
  const Eigen::Vector3d r(1.5, 1.0, 0.5);
  const double exact = 4.0 / 3.0 * M_PI * r.prod();
  const LabelSurface iso = only_surface(test::ellipsoid_image(r, {0.05, 0.05, 0.05}));
  require_valid_solid(iso.mesh);
  CHECK_THAT(iso.mesh_volume, WithinRel(exact, 0.02));
  // Anisotropic voxels (0.075, 0.05, 0.025) have the same volume as the isotropic ones above.
  const LabelSurface aniso = only_surface(test::ellipsoid_image(r, {0.075, 0.05, 0.025}));
  require_valid_solid(aniso.mesh);
  CHECK_THAT(aniso.mesh_volume, WithinRel(exact, 0.02));
  CHECK_THAT(aniso.mesh_volume, WithinRel(iso.mesh_volume, 0.01));
  // Voxel size scales the mesh exactly: a sphere image read with voxels (1.5h, h, 0.5h) is the ellipsoid.
  LabelImage sphere = test::ellipsoid_image({1, 1, 1}, {0.1, 0.1, 0.1});
  const double sphere_volume = only_surface(sphere).mesh_volume;
  sphere.voxel_size = {0.15, 0.1, 0.05};
  CHECK_THAT(only_surface(sphere).mesh_volume, WithinRel(sphere_volume * 0.75, 1e-12));

  // An axis-aligned box of 20x10x6 voxels: flat faces are exact, edges and corners chamfered.
  for (double h : {0.1, 0.05}) {
    const LabelImage box = test::make_image({static_cast<std::int64_t>(std::lround(2.0 / h)) + 2,
                                             static_cast<std::int64_t>(std::lround(1.0 / h)) + 2,
                                             static_cast<std::int64_t>(std::lround(0.6 / h)) + 2},
                                            {h, h, h}, [&](const Eigen::Vector3d& p) {
                                              return std::abs(p.x()) < 1 && std::abs(p.y()) < 0.5 &&
                                                             std::abs(p.z()) < 0.3
                                                         ? 1u
                                                         : 0u;
                                            });
    const LabelSurface s = only_surface(box);
    require_valid_solid(s.mesh);
    CHECK_THAT(s.voxel_volume, WithinRel(1.2, 1e-9));
    const Eigen::Vector3d ext = s.mesh.V.colwise().maxCoeff() - s.mesh.V.colwise().minCoeff();
    CHECK_THAT(ext.x(), WithinAbs(2.0, 1e-12));
    CHECK_THAT(ext.y(), WithinAbs(1.0, 1e-12));
    CHECK_THAT(ext.z(), WithinAbs(0.6, 1e-12));
    CHECK(s.mesh_volume < 1.2);
    CHECK_THAT(s.mesh_volume, WithinRel(1.2, 0.2 * h / 0.1));
  }
}

TEST_CASE("label statistics, border flags, label filter and min_voxels", "[imaging]") {
  LabelImage im = test::make_image({20, 20, 20}, {1, 1, 1}, [](const Eigen::Vector3d& p) -> std::uint32_t {
    if ((p - Eigen::Vector3d(-4, -4, -4)).norm() < 3) return 3;
    if (p.x() > 9) return 5; // the last layer along x: touches the border
    if ((p - Eigen::Vector3d(4, 4, 4)).norm() < 1) return 9;
    return 0;
  });
  const auto stats = label_statistics(im);
  REQUIRE(stats.size() == 3);
  CHECK(stats[0].label == 3);
  CHECK_FALSE(stats[0].touches_border);
  CHECK(stats[1].label == 5);
  CHECK(stats[1].touches_border);
  CHECK(stats[1].voxel_count == 400);
  CHECK(stats[2].label == 9);

  LabelSurfaceOptions o;
  o.min_voxels = 10;
  o.surface.method = SurfaceMethod::Staircase;
  LabelSurfaceResult r = label_surfaces(im, o);
  REQUIRE(r.surfaces.size() == 2);
  CHECK(r.surfaces[0].statistics.label == 3);
  CHECK(r.surfaces[1].statistics.label == 5);
  CHECK(r.skipped_labels == std::vector<std::uint32_t>{9});
  for (const auto& s : r.surfaces) require_valid_solid(s.mesh);
  // The border label is closed too: the image is padded with void.
  CHECK_THAT(r.surfaces[1].mesh_volume, WithinRel(400.0, 0.1));

  o.labels = {5};
  r = label_surfaces(im, o);
  REQUIRE(r.surfaces.size() == 1);
  CHECK(r.surfaces[0].statistics.label == 5);

  const ParticleSet ps = label_particles(im, "img.mhd");
  REQUIRE(ps.size() == 3);
  CHECK(ps[2].name == "label 9");
  CHECK(ps[2].source == "img.mhd");

  o.min_voxels = 0;
  CHECK_THROWS_AS(label_surfaces(im, o), InvalidInputError);
  im.labels.pop_back();
  CHECK_THROWS_AS(label_surfaces(im), InvalidInputError);
}

TEST_CASE("meshing is deterministic", "[imaging]") {
  const LabelImage im = test::ellipsoid_image({1, 0.7, 0.4}, {0.1, 0.1, 0.1});
  for (SurfaceMethod m : {SurfaceMethod::Staircase, SurfaceMethod::Smooth, SurfaceMethod::ThinPlate}) {
    const Mesh a = only_surface(im, m).mesh, b = only_surface(im, m).mesh;
    CHECK(a.V == b.V);
    CHECK(a.F == b.F);
  }
}
