// What real exporters write: ASCII PLY lines with trailing values, OBJ line continuation and dangling
// vn/vt references, GLB without JSON padding, glTF buffers (data URI, external file, GLB chunk) and node
// hierarchies, 3MF with the material extension and components, symlink loops. The files come from
// scripts/make_reader_data.py (tests/data/readers/); every expected number is derived from the unit
// cube and the transforms written there.
#include "grainshape/core/exceptions.h"
#include "grainshape/core/io.h"
#include "grainshape/core/mass_properties.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>

#include <unistd.h>

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using grainshape::Mesh;

namespace {

std::string data(const std::string& name) { return std::string(GRAINSHAPE_TEST_DATA_DIR) + "/readers/" + name; }

struct Read {
  grainshape::ParticleSet particles;
  std::vector<std::string> warnings;
};

Read read(const std::string& path) {
  Read r;
  grainshape::ReadOptions o;
  o.warnings = &r.warnings;
  r.particles = grainshape::read_particles(path, o);
  return r;
}

bool any_contains(const std::vector<std::string>& lines, const std::string& phrase) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(phrase) != std::string::npos; });
}

/// Every vertex of `m` is one of the 8 corners lo + {0, s}^3 (to 1e-14) and every corner is used.
void check_box(const Mesh& m, const Eigen::RowVector3d& lo, const Eigen::RowVector3d& size) {
  REQUIRE(m.num_vertices() == 8);
  CHECK(m.num_faces() == 12);
  std::vector<int> seen(8, 0);
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
    int corner = 0;
    for (int k = 0; k < 3; ++k) {
      const double x = m.V(i, k);
      const bool at_lo = std::abs(x - lo(k)) < 1e-14, at_hi = std::abs(x - (lo(k) + size(k))) < 1e-14;
      INFO("vertex " << i << " coordinate " << k << " = " << x);
      CHECK((at_lo || at_hi));
      corner |= at_hi ? 1 << k : 0;
    }
    ++seen[static_cast<std::size_t>(corner)];
  }
  CHECK(std::count(seen.begin(), seen.end(), 1) == 8);
  CHECK_THAT(grainshape::signed_volume(m), WithinAbs(std::abs(size.prod()), 1e-13)); // positive: still outward
}

} // namespace

TEST_CASE("ASCII PLY: values beyond the declared properties are skipped per line, with a warning", "[io][readers]") {
  const std::string path = data("vcg_extra_values.ply");
  const Read r = read(path);
  REQUIRE(r.particles.size() == 1);
  check_box(r.particles[0].mesh, {0, 0, 0}, {1, 1, 1});
  REQUIRE(r.warnings.size() == 2);
  CHECK(any_contains(r.warnings, path + ": ASCII PLY: 12 'face' lines hold 24 values beyond"));
  CHECK(any_contains(r.warnings, path + ": ASCII PLY: 1 'vertex' line holds 1 value beyond"));
  // The vertex reader of point clouds reports the same.
  const auto v = grainshape::read_ply_vertices(path);
  CHECK(v.V.rows() == 8);
  CHECK(any_contains(v.warnings, "'vertex' line holds 1 value"));
}

TEST_CASE("ASCII PLY: a line with fewer values than the properties is an error naming the line", "[io][readers]") {
  const std::string path = (fs::temp_directory_path() / ("grainshape_short_line_" + std::to_string(::getpid()) + ".ply")).string();
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
               "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", f);
    std::fclose(f);
  }
  try {
    grainshape::read_mesh(path);
    FAIL("no error");
  } catch (const grainshape::IOError& e) {
    CHECK_THAT(e.what(), Contains(path + ": ASCII PLY body line 2: element 'vertex' entry 1 has 2 values"));
  }
  fs::remove(path);
}

TEST_CASE("OBJ: backslash line continuation, before LF and before CRLF", "[io][readers]") {
  const Read r = read(data("continuation.obj"));
  REQUIRE(r.particles.size() == 1);
  check_box(r.particles[0].mesh, {0, 0, 0}, {1, 1, 1});
  CHECK(r.warnings.empty());
}

TEST_CASE("OBJ: references to normals and texture coordinates never defined are dropped, with a warning", "[io][readers]") {
  const std::string path = data("dangling_normals.obj");
  const Read r = read(path);
  REQUIRE(r.particles.size() == 1);
  check_box(r.particles[0].mesh, {0, 0, 0}, {1, 1, 1});
  REQUIRE(r.warnings.size() == 1);
  CHECK_THAT(r.warnings[0], Contains(path + ": OBJ: 36 face corners refer to normals (vn) never defined, 18 face corners "
                                            "refer to texture coordinates (vt) never defined (first on line 10)"));
  grainshape::ReadOptions normals;
  normals.keep_normals = true;
  CHECK_FALSE(grainshape::read_mesh(path, normals).has_normals());
}

TEST_CASE("GLB whose JSON chunk is not padded to 4 bytes reads, translation and scale applied", "[io][readers]") {
  const std::string path = data("unpadded_json.glb");
  const Read r = read(path);
  REQUIRE(r.particles.size() == 1);
  CHECK(r.particles[0].name == "moved");
  check_box(r.particles[0].mesh, {10, 20, 30}, {2, 2, 2});
  CHECK(any_contains(r.warnings, "is not a multiple of 4"));
}

TEST_CASE("glTF: data-URI buffer, matrix parent and TRS child, interleaved stride, uint8 indices", "[io][readers]") {
  const std::string path = data("hierarchy_data_uri.gltf");
  const Read r = read(path);
  REQUIRE(r.particles.size() == 2);
  // child: rotated 90 degrees about z (x, y, z) -> (-y, x, z), moved by (0, 3, 0), then by the parent's (5, 0, 0).
  CHECK(r.particles[0].name == "child");
  check_box(r.particles[0].mesh, {4, 3, 0}, {1, 1, 1});
  CHECK(r.particles[1].name == "plain");
  check_box(r.particles[1].mesh, {0, 0, 0}, {1, 1, 1});
  CHECK(r.warnings.empty());
  // The interleaved normals (0 0 1) come through the rotation unchanged.
  grainshape::ReadOptions o;
  o.keep_normals = true;
  o.weld_identical = false;
  const auto with_normals = grainshape::read_particles(path, o);
  REQUIRE(with_normals[0].mesh.has_normals());
  CHECK_THAT(with_normals[0].mesh.N(5, 2), WithinAbs(1.0, 1e-15));
  // read_mesh merges the two.
  CHECK(grainshape::read_mesh(path).num_faces() == 24);
}

TEST_CASE("glTF: external .bin buffer (percent-encoded name), a mirroring scale keeps the faces outward", "[io][readers]") {
  const Read r = read(data("external_buffer.gltf"));
  REQUIRE(r.particles.size() == 1);
  check_box(r.particles[0].mesh, {-1, 0, 0}, {1, 1, 1});
}

TEST_CASE("3MF: material extension ignored, components and build transforms applied, supports skipped", "[io][readers]") {
  const std::string path = data("materials_components.3mf");
  const Read r = read(path);
  REQUIRE(r.particles.size() == 2);
  // item 1: transform "0 1 0 -1 0 0 0 0 1 10 20 30" maps (x, y, z) to (10 - y, 20 + x, 30 + z) (§3.3).
  CHECK(r.particles[0].name == "cube");
  check_box(r.particles[0].mesh, {9, 20, 30}, {1, 1, 1});
  const Mesh& b = r.particles[1].mesh;
  CHECK(r.particles[1].name == "pair");
  CHECK(b.num_vertices() == 16);
  CHECK(b.num_faces() == 24);
  // Two unit cubes 2 apart in x, the pair scaled by 2 and moved down by 5: volume 2 * 8.
  CHECK_THAT(grainshape::signed_volume(b), WithinAbs(16.0, 1e-12));
  CHECK(b.V.colwise().minCoeff() == Eigen::RowVector3d(0, 0, -5));
  CHECK(b.V.colwise().maxCoeff() == Eigen::RowVector3d(6, 2, -3));
  CHECK(any_contains(r.warnings, "1 build item of type support or other ignored"));
  CHECK(any_contains(r.warnings, "material and colour properties"));
}

TEST_CASE("3MF files from slicers with the material extension (shared data)", "[io][readers]") {
  const fs::path dir = fs::path(GRAINSHAPE_SHARED_DATA_DIR) / "meshes";
  if (!fs::exists(dir / "counterX.3MF") || !fs::exists(dir / "cube_and_sphere_same_name.3mf")) {
    WARN(dir << " lacks the shared 3MF files; skipping");
    return;
  }
  const auto counter = grainshape::read_particles((dir / "counterX.3MF").string());
  REQUIRE(counter.size() == 1);
  CHECK(counter[0].name == "counterX");
  CHECK(counter[0].mesh.num_faces() == 8080);
  CHECK(counter[0].mesh.num_vertices() == 4661);
  const auto two = grainshape::read_particles((dir / "cube_and_sphere_same_name.3mf").string());
  REQUIRE(two.size() == 2);
  // The box: 39.998 x 40 x 39.998 (y from 42.998 to 82.998), its corner (0, 42.998, 0) moved by the
  // item's (-19.999, -62.998, 0).
  const Mesh& cube = two[0].mesh;
  CHECK(cube.num_faces() == 12);
  CHECK_THAT(grainshape::signed_volume(cube), WithinRel(39.998 * 40.0 * 39.998, 1e-12));
  CHECK_THAT(cube.V.col(0).minCoeff(), WithinAbs(-19.999, 1e-12));
  CHECK_THAT(cube.V.col(1).minCoeff(), WithinAbs(-20.0, 1e-12));
  CHECK(two[1].mesh.num_faces() == 5120);
  CHECK(grainshape::signed_volume(two[1].mesh) > 0);
}

TEST_CASE("a symlink loop is reported as a symlink loop, not as a missing file", "[io][readers]") {
  const fs::path dir = fs::temp_directory_path() / ("grainshape_loop_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path a = dir / "a.stl", b = dir / "b.stl";
  fs::create_symlink(b, a);
  fs::create_symlink(a, b);
  try {
    grainshape::read_mesh(a.string());
    FAIL("no error");
  } catch (const grainshape::IOError& e) {
    CHECK_THAT(e.what(), Contains(a.string() + ": symlink loop"));
  }
  fs::remove_all(dir);
}
