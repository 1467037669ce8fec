// imaging::load_particles: every input kind through one call, with typed provenance.
#include "grainshape/imaging/load_particles.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/core/io.h"
#include "grainshape/core/mass_properties.h"
#include "grainshape/core/primitives.h"
#include "grainshape/imaging/image_io.h"
#include "grainshape/imaging/point_cloud_io.h"
#include "imaging/test_images.h"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace grainshape;
using namespace grainshape::imaging;
using Catch::Matchers::WithinRel;
namespace fs = std::filesystem;

namespace {
fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / "grainshape_load_particles_tests";
  fs::create_directories(d);
  return d;
}
} // namespace

TEST_CASE("load_particles: a labelled image gives one particle per label with its provenance", "[imaging][load_particles]") {
  // Two labels: a sphere of radius 6 voxels (label 2) and a 3x3x3 block (label 7).
  LabelImage im = test::make_image({31, 21, 21}, {0.5, 0.5, 0.5}, [](const Eigen::Vector3d& p) -> std::uint32_t {
    if ((p - Eigen::Vector3d(-3, 0, 0)).norm() <= 3) return 2;
    if ((p - Eigen::Vector3d(4.5, 0, 0)).cwiseAbs().maxCoeff() < 0.7) return 7;
    return 0;
  });
  const std::string path = (scratch() / "two.mhd").string();
  write_metaimage(path, im);
  CHECK(input_kind(path) == InputKind::Image);
  const ParticleInput in = load_particles(path);
  REQUIRE(in.kind == InputKind::Image);
  REQUIRE(in.particles.size() == 2);
  REQUIRE(in.info.size() == 2);
  // Same surfaces as label_surfaces on the image in memory.
  const LabelSurfaceResult ref = label_surfaces(im);
  for (std::size_t i = 0; i < 2; ++i) {
    REQUIRE(in.info[i].image.has_value());
    CHECK_FALSE(in.info[i].tet.has_value());
    const ImageParticleInfo& info = *in.info[i].image;
    CHECK(info.statistics.label == ref.surfaces[i].statistics.label);
    CHECK(info.statistics.voxel_count == ref.surfaces[i].statistics.voxel_count);
    CHECK(in.particles[i].mesh.V == ref.surfaces[i].mesh.V);
    CHECK(in.particles[i].mesh.F == ref.surfaces[i].mesh.F);
    CHECK(in.particles[i].source == path);
    CHECK(info.voxel_size == Eigen::Vector3d::Constant(0.5));
    CHECK_THAT(info.mesh_volume, WithinRel(signed_volume(in.particles[i].mesh), 1e-12));
    CHECK(info.surface == SurfaceMethod::Smooth);
    CHECK(info.under_resolved); // 27 and ~900 voxels
  }
  CHECK(in.particles[0].name == "label 2");
  CHECK(in.info[1].image->statistics.voxel_count == 27);
  // Options reach the image path: voxel size, label filter, surface method.
  LoadParticlesOptions o;
  o.voxel_size = Eigen::Vector3d(1, 1, 1);
  o.surfaces.labels = {7};
  o.surfaces.surface.method = SurfaceMethod::Staircase;
  const ParticleInput one = load_particles(path, o);
  REQUIRE(one.particles.size() == 1);
  // The staircase chamfers the block's edges (docs/imaging.md); the smooth default keeps the voxels' volume.
  CHECK(signed_volume(one.particles[0].mesh) < 27.0 - 1);
  CHECK_THAT(in.info[1].image->mesh_volume, WithinRel(27 * 0.125, 1e-6));
  CHECK(one.info[0].image->surface == SurfaceMethod::Staircase);
  o.surfaces.labels = {99};
  CHECK_THROWS_AS(load_particles(path, o), IOError);
}

TEST_CASE("load_particles: meshes, isolated vertices, point clouds and errors", "[imaging][load_particles]") {
  Mesh cube = box(2, 2, 2);
  const std::string obj = (scratch() / "cube.obj").string();
  write_mesh(obj, cube);
  const ParticleInput m = load_particles(obj);
  CHECK(m.kind == InputKind::Mesh);
  REQUIRE(m.particles.size() == 1);
  CHECK_FALSE(m.info[0].image.has_value());
  CHECK(m.info[0].isolated_vertices_removed == 0);
  CHECK_THAT(signed_volume(m.particles[0].mesh), WithinRel(8.0, 1e-14));

  // Two isolated vertices: removed by default and counted; kept on request.
  Mesh loose = cube;
  loose.V.conservativeResize(cube.V.rows() + 2, 3);
  loose.V.bottomRows(2) << 9, 9, 9, -9, -9, -9;
  const std::string off = (scratch() / "loose.off").string();
  write_mesh(off, loose);
  CHECK(load_particles(off).info[0].isolated_vertices_removed == 2);
  CHECK(load_particles(off).particles[0].mesh.V.rows() == cube.V.rows());
  LoadParticlesOptions keep;
  keep.remove_isolated_vertices = false;
  CHECK(load_particles(off, keep).particles[0].mesh.V.rows() == cube.V.rows() + 2);

  // A point cloud: the reconstructed hull of an icosphere's vertices.
  PointCloud cloud;
  cloud.points = icosphere(1.0, 2).V;
  const std::string xyz = (scratch() / "ball.xyz").string();
  write_xyz(xyz, cloud);
  LoadParticlesOptions hull;
  hull.reconstruction.method = ReconstructionMethod::ConvexHull;
  const ParticleInput c = load_particles(xyz, hull);
  CHECK(c.kind == InputKind::PointCloud);
  REQUIRE(c.info[0].cloud.has_value());
  CHECK(c.info[0].cloud->points == cloud.points.rows());
  CHECK(c.particles[0].name == "reconstruction");
  CHECK_THAT(c.info[0].cloud->mesh_volume, WithinRel(signed_volume(icosphere(1.0, 2)), 1e-12));

  // Errors name the file.
  const std::string missing = (scratch() / "missing.stl").string();
  try {
    load_particles(missing);
    FAIL("no exception");
  } catch (const IOError& e) {
    CHECK(std::string(e.what()).rfind(missing, 0) == 0);
  }
  CHECK(to_string(InputKind::TetMesh) == "tet_mesh");
}
