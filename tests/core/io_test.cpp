// Round trips through every writable format, exact doubles for OBJ/PLY/OFF, STL welding, OBJ groups,
// PLY variants and the shared data files.
#include "grainshape/core/exceptions.h"
#include "grainshape/core/io.h"
#include "grainshape/core/primitives.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include <unistd.h>

namespace fs = std::filesystem;
using grainshape::Mesh;
using grainshape::Triangles;

namespace {

/// A scratch folder per test process, removed at exit.
const fs::path& scratch() {
  static const struct Dir {
    fs::path path;
    Dir() : path(fs::temp_directory_path() / ("grainshape_io_test_" + std::to_string(::getpid()))) {
      fs::create_directories(path);
    }
    ~Dir() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  } dir;
  return dir.path;
}

std::string temp(const std::string& name) { return (scratch() / name).string(); }

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

/// An octahedron with irregular, non-representable-in-float coordinates, faces outward.
Mesh octahedron() {
  Mesh m;
  m.V.resize(6, 3);
  m.V << 1.1, 0.2, 0.3, -0.9, 0.1, -0.2, 0.15, 1.3, 0.05, -0.1, -1.2, 0.2, 0.2, -0.1, 1.05, 0.1, 0.3, -0.95;
  m.V.rowwise() += Eigen::RowVector3d(12.345, -6.789, 101.5);
  m.F.resize(8, 3);
  m.F << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
  return m;
}

/// A closed torus of n*m vertices and 2*n*m triangles (R = 10, r = 3).
Mesh torus(int n, int m) {
  Mesh t;
  t.V.resize(n * m, 3);
  t.F.resize(2 * n * m, 3);
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * pi * i / n;
      const double v = 2 * pi * j / m;
      t.V.row(i * m + j) << (10 + 3 * std::cos(v)) * std::cos(u), (10 + 3 * std::cos(v)) * std::sin(u), 3 * std::sin(v);
      const int a = i * m + j;
      const int b = ((i + 1) % n) * m + j;
      const int c = ((i + 1) % n) * m + (j + 1) % m;
      const int d = i * m + (j + 1) % m;
      t.F.row(2 * a) << a, b, c;
      t.F.row(2 * a + 1) << a, c, d;
    }
  return t;
}

/// Number of undirected edges used by other than exactly two faces.
std::size_t edges_not_in_two_faces(const Mesh& m) {
  std::map<std::pair<int, int>, int> count;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      int a = m.F(f, k);
      int b = m.F(f, (k + 1) % 3);
      ++count[{std::min(a, b), std::max(a, b)}];
    }
  return static_cast<std::size_t>(std::count_if(count.begin(), count.end(), [](const auto& e) { return e.second != 2; }));
}

/// Faces as triples rotated to start at their smallest index, sorted: equal for meshes whose faces
/// differ only by order and rotation.
std::vector<std::array<int, 3>> canonical_faces(const Triangles& F, const std::vector<int>& map = {}) {
  std::vector<std::array<int, 3>> out;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    std::array<int, 3> t{F(f, 0), F(f, 1), F(f, 2)};
    if (!map.empty())
      for (int& i : t) i = map[static_cast<std::size_t>(i)];
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    out.push_back(t);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void require_bit_exact(const Mesh& a, const Mesh& b) {
  REQUIRE(a.V.rows() == b.V.rows());
  REQUIRE(a.F.rows() == b.F.rows());
  for (Eigen::Index i = 0; i < a.V.rows(); ++i)
    for (int k = 0; k < 3; ++k) REQUIRE(std::memcmp(&a.V(i, k), &b.V(i, k), sizeof(double)) == 0);
  REQUIRE(a.F == b.F);
}

/// For each vertex of `read`, the vertex of `original` at the same place (within float precision).
std::vector<int> match_vertices(const Mesh& original, const Mesh& read) {
  std::vector<int> map(static_cast<std::size_t>(read.V.rows()), -1);
  for (Eigen::Index i = 0; i < read.V.rows(); ++i) {
    Eigen::Index best = 0;
    (original.V.rowwise() - read.V.row(i)).rowwise().squaredNorm().minCoeff(&best);
    map[static_cast<std::size_t>(i)] = static_cast<int>(best);
  }
  return map;
}

void require_close(double expected, double actual) {
  REQUIRE_THAT(actual, Catch::Matchers::WithinRel(expected, 1e-6) || Catch::Matchers::WithinAbs(expected, 1e-9));
}

} // namespace

TEST_CASE("17-significant-digit vertices round-trip bit-exactly through OBJ, PLY and OFF", "[io]") {
  Mesh m;
  m.V.resize(4, 3);
  m.V << 123456.789012345678, -0.000123456789012345, 1e-9, 0.1, 0.2, 0.3, -1.0 / 3.0, 2.0 / 3.0, 1e300,
      5e-324, -0.0, 0.7;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 2, 3;
  struct Case {
    const char* file;
    grainshape::Encoding encoding;
  };
  for (const Case& c : {Case{"exact.obj", grainshape::Encoding::Default}, Case{"exact_ascii.ply", grainshape::Encoding::Ascii},
                        Case{"exact_binary.ply", grainshape::Encoding::Binary}, Case{"exact.off", grainshape::Encoding::Default}}) {
    SECTION(c.file) {
      const std::string path = temp(c.file);
      grainshape::write_mesh(path, m, {c.encoding, true});
      const Mesh back = grainshape::read_mesh(path);
      require_bit_exact(m, back);
    }
  }
}

TEST_CASE("every writable format round-trips counts, coordinates and faces", "[io]") {
  const Mesh m = octahedron();
  const auto formats = grainshape::supported_formats();
  std::vector<std::string> tried;
  for (const auto& f : formats) {
    if (!f.writable) continue;
    const std::string path = temp("roundtrip." + f.extension);
    INFO("format " << f.extension << " (" << f.backend << ")");
    REQUIRE_NOTHROW(grainshape::write_mesh(path, m));
    REQUIRE(fs::file_size(path) > 0);
    if (!f.readable) continue; // assxml, json, pbrt: write-only in assimp
    if (f.extension == "stp") {
      // assimp writes STEP AP214 ("automotive_design") but reads .stp only as IFC: a clean error, no crash.
      CHECK_THROWS_AS(grainshape::read_mesh(path), grainshape::IOError);
      continue;
    }
    tried.push_back(f.extension);
    const Mesh back = grainshape::read_mesh(path);
    CHECK(back.num_vertices() == m.num_vertices());
    CHECK(back.num_faces() == m.num_faces());
    if (back.num_vertices() != m.num_vertices() || back.num_faces() != m.num_faces()) continue;
    if (f.double_precision) {
      require_bit_exact(m, back);
      continue;
    }
    const auto map = match_vertices(m, back);
    CHECK(std::set<int>(map.begin(), map.end()).size() == map.size());
    for (Eigen::Index i = 0; i < back.V.rows(); ++i)
      for (int k = 0; k < 3; ++k) require_close(m.V(map[static_cast<std::size_t>(i)], k), back.V(i, k));
    CHECK(canonical_faces(back.F, map) == canonical_faces(m.F));
  }
  for (const char* ext : {"stl", "obj", "ply", "off", "3mf", "glb", "gltf", "dae", "x3d", "fbx", "3ds", "x", "assbin"})
    CHECK(std::find(tried.begin(), tried.end(), ext) != tried.end());
}

TEST_CASE("STL and PLY encodings both round-trip", "[io]") {
  const Mesh m = octahedron();
  for (auto enc : {grainshape::Encoding::Ascii, grainshape::Encoding::Binary}) {
    const std::string stl = temp(enc == grainshape::Encoding::Ascii ? "enc_a.stl" : "enc_b.stl");
    grainshape::write_mesh(stl, m, {enc, true});
    const Mesh s = grainshape::read_mesh(stl);
    REQUIRE(s.num_vertices() == 6);
    const auto map = match_vertices(m, s);
    REQUIRE(canonical_faces(s.F, map) == canonical_faces(m.F));
    for (Eigen::Index i = 0; i < 6; ++i)
      for (int k = 0; k < 3; ++k) require_close(m.V(map[static_cast<std::size_t>(i)], k), s.V(i, k));
    std::ifstream in(stl, std::ios::binary);
    std::string head(5, '\0');
    in.read(head.data(), 5);
    CHECK((head == "solid") == (enc == grainshape::Encoding::Ascii));
  }
}

TEST_CASE("STL welding gives a closed shared-vertex torus", "[io]") {
  const Mesh t = torus(200, 150); // 30,000 vertices, 60,000 faces
  REQUIRE(edges_not_in_two_faces(t) == 0);
  for (auto enc : {grainshape::Encoding::Binary, grainshape::Encoding::Ascii}) {
    const std::string path = temp(enc == grainshape::Encoding::Binary ? "torus_b.stl" : "torus_a.stl");
    grainshape::write_mesh(path, t, {enc, true});
    const Mesh back = grainshape::read_mesh(path);
    CHECK(back.num_faces() == 60000);
    CHECK(back.num_vertices() == 30000);
    CHECK(edges_not_in_two_faces(back) == 0);
    const Mesh unwelded = grainshape::read_mesh(path, {false, false});
    CHECK(unwelded.num_vertices() == 180000);
  }
}

TEST_CASE("OBJ: face forms, negative indices, polygons, normals", "[io]") {
  const std::string path = temp("forms.obj");
  write_text(path,
             "# quad and triangle in the forms OBJ allows\n"
             "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\n"
             "vt 0 0\nvt 1 0\nvt 1 1\n"
             "vn 0 0 -1\nvn 0 0 1\n"
             "f 1/1/1 4/2/1 3/3/1 2/1/1\n"
             "f -4//2 -3//2 -1//2\n"
             "f 3/1 4/2 5/3\n"
             "l 1 2\n");
  const Mesh m = grainshape::read_mesh(path);
  REQUIRE(m.num_vertices() == 5);
  REQUIRE(m.num_faces() == 4);
  CHECK(m.F.row(0) == Eigen::RowVector3i(0, 3, 2));
  CHECK(m.F.row(1) == Eigen::RowVector3i(0, 2, 1));
  CHECK(m.F.row(2) == Eigen::RowVector3i(1, 2, 4));
  CHECK(m.F.row(3) == Eigen::RowVector3i(2, 3, 4));
  CHECK_FALSE(m.has_normals()); // vertex 5 has no vn, and 1..3 get two different ones

  const std::string with_n = temp("normals.obj");
  write_text(with_n, "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 1\nvn 0.6 0 0.8\nf 1//1 2//2 3//3\n");
  const Mesh n = grainshape::read_mesh(with_n, {true, true});
  REQUIRE(n.has_normals());
  CHECK(n.N.row(2) == Eigen::RowVector3d(0.6, 0, 0.8));
  CHECK_FALSE(grainshape::read_mesh(with_n).has_normals()); // keep_normals is off by default

  Mesh oct = octahedron();
  oct.N = oct.V.rowwise().normalized();
  for (const char* file : {"normals_rt.obj", "normals_rt.ply", "normals_rt.off"}) {
    INFO(file);
    grainshape::write_mesh(temp(file), oct);
    const Mesh back = grainshape::read_mesh(temp(file), {true, true});
    REQUIRE(back.has_normals());
    CHECK(back.N == oct.N);
  }
}

TEST_CASE("OBJ groups become separate particles", "[io]") {
  const std::string path = temp("two_objects.obj");
  write_text(path,
             "o first\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n"
             "g second\nv 5 0 0\nv 6 0 0\nv 5 1 0\nv 5 0 1\nf -4 -2 -3\nf -4 -3 -1\nf -3 -2 -1\nf -4 -1 -2\n");
  const auto set = grainshape::read_particles(path);
  REQUIRE(set.size() == 2);
  CHECK(set[0].name == "first");
  CHECK(set[1].name == "second");
  CHECK(set[0].source == path);
  for (const auto& p : set) {
    CHECK(p.mesh.num_vertices() == 4);
    CHECK(p.mesh.num_faces() == 4);
    CHECK(edges_not_in_two_faces(p.mesh) == 0);
  }
  CHECK(set[1].mesh.V(0, 0) == 5.0);
  const Mesh all = grainshape::read_mesh(path);
  CHECK(all.num_vertices() == 8);
  CHECK(all.num_faces() == 8);
}

TEST_CASE("PLY: big-endian float vertices, ushort/uint lists, extra properties and elements", "[io]") {
  std::string ply =
      "ply\nformat binary_big_endian 1.0\ncomment a quad and a triangle\n"
      "element vertex 5\nproperty float x\nproperty uchar red\nproperty float y\nproperty float z\n"
      "element face 2\nproperty ushort flags\nproperty list uint16 uint32 vertex_indices\n"
      "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  const auto be = [&](auto v) {
    unsigned char b[sizeof v];
    std::memcpy(b, &v, sizeof v);
    for (std::size_t i = sizeof v; i-- > 0;) ply += static_cast<char>(b[i]);
  };
  const float xyz[5][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5f, 0.5f, 1}};
  for (const auto& p : xyz) {
    be(p[0]);
    be(std::uint8_t{200});
    be(p[1]);
    be(p[2]);
  }
  be(std::uint16_t{7});
  be(std::uint16_t{4});
  for (std::uint32_t i : {0u, 1u, 2u, 3u}) be(i);
  be(std::uint16_t{7});
  be(std::uint16_t{3});
  for (std::uint32_t i : {0u, 1u, 4u}) be(i);
  be(std::int32_t{0});
  be(std::int32_t{1});
  const std::string path = temp("big_endian.ply");
  write_text(path, ply);
  const Mesh m = grainshape::read_mesh(path);
  REQUIRE(m.num_vertices() == 5);
  REQUIRE(m.num_faces() == 3);
  CHECK(m.V.row(4) == Eigen::RowVector3d(0.5, 0.5, 1));
  CHECK(m.F.row(1) == Eigen::RowVector3i(0, 2, 3));
  CHECK(m.F.row(2) == Eigen::RowVector3i(0, 1, 4));

  // The same content mislabelled as .dat is still recognised by its "ply" magic; OFF by its header.
  const std::string renamed = temp("big_endian_renamed.dat");
  write_text(renamed, ply);
  CHECK(grainshape::read_mesh(renamed).num_faces() == 3);
  const std::string off = temp("quad.mesh_off");
  write_text(off, "OFF\n# a quad\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  CHECK(grainshape::read_mesh(off).num_faces() == 2);
}

TEST_CASE("read_ply_vertices: point clouds and the vertices of meshes, same parser as read_mesh", "[io]") {
  // A point cloud: a vertex element only, with normals and an extra property.
  const std::string cloud = temp("cloud.ply");
  write_text(cloud, "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
                    "property float confidence\nproperty double nx\nproperty double ny\nproperty double nz\nend_header\n"
                    "0.1 0.2 0.30000000000000004 9 0 0 1\n1 0 0 9 1 0 0\n-2.5 1e-300 7 9 0 1 0\n");
  using grainshape::PlyVertices, grainshape::read_ply_vertices, grainshape::ply_face_count;
  const PlyVertices c = read_ply_vertices(cloud);
  REQUIRE(c.V.rows() == 3);
  REQUIRE(c.N.rows() == 3);
  CHECK(c.faces == 0);
  CHECK(c.V(0, 2) == 0.30000000000000004);
  CHECK(c.V(2, 1) == 1e-300);
  CHECK(c.N.row(1) == Eigen::RowVector3d(1, 0, 0));
  CHECK(ply_face_count(cloud) == 0);
  // A mesh: the vertices in file order, the faces only counted.
  const Mesh m = grainshape::box(1, 2, 3, 1);
  const std::string mesh = temp("box_vertices.ply");
  grainshape::write_mesh(mesh, m);
  const PlyVertices b = read_ply_vertices(mesh);
  CHECK(b.V == m.V);
  CHECK(b.N.rows() == 0);
  CHECK(b.faces == static_cast<std::uint64_t>(m.F.rows()));
  CHECK(ply_face_count(mesh) == static_cast<std::uint64_t>(m.F.rows()));
  // Errors name the file and the problem.
  const std::string empty = temp("no_points.ply");
  write_text(empty, "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nend_header\n");
  CHECK_THROWS_WITH(read_ply_vertices(empty), Catch::Matchers::StartsWith(empty + ": no points in the file"));
  const std::string nan = temp("nan_point.ply");
  write_text(nan, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 inf 0\n");
  CHECK_THROWS_WITH(read_ply_vertices(nan), Catch::Matchers::StartsWith(nan + ": vertex 0 has a non-finite coordinate"));
  CHECK_THROWS_AS(ply_face_count(temp("absent.ply")), grainshape::IOError);
}

TEST_CASE("extensions are case-insensitive", "[io]") {
  const Mesh m = octahedron();
  for (const char* file : {"UPPER.STL", "Mixed.Obj", "UPPER.PLY", "UPPER.OFF", "UPPER.GLB"}) {
    INFO(file);
    grainshape::write_mesh(temp(file), m);
    CHECK(grainshape::read_mesh(temp(file)).num_faces() == 8);
  }
}

TEST_CASE("supported_formats lists ours and assimp's, sorted and unique", "[io]") {
  const auto formats = grainshape::supported_formats();
  REQUIRE(std::is_sorted(formats.begin(), formats.end(), [](const auto& a, const auto& b) { return a.extension < b.extension; }));
  REQUIRE(std::adjacent_find(formats.begin(), formats.end(), [](const auto& a, const auto& b) { return a.extension == b.extension; }) ==
          formats.end());
  std::map<std::string, grainshape::FileFormat> by_ext;
  for (const auto& f : formats) by_ext[f.extension] = f;
  for (const char* ext : {"obj", "ply", "off"}) {
    CHECK(by_ext[ext].backend == "grainshape");
    CHECK(by_ext[ext].double_precision);
  }
  CHECK(by_ext["stl"].backend == "grainshape");
  CHECK_FALSE(by_ext["stl"].double_precision);
  for (const char* ext : {"3mf", "glb", "gltf"}) { // our readers, assimp's writers (32-bit floats)
    INFO(ext);
    CHECK(by_ext[ext].backend == "grainshape/assimp");
    CHECK(by_ext[ext].readable);
    CHECK(by_ext[ext].writable);
    CHECK_FALSE(by_ext[ext].double_precision);
  }
  for (const char* ext : {"dae", "fbx", "x3d", "3ds"}) {
    INFO(ext);
    CHECK(by_ext[ext].backend == "assimp");
    CHECK(by_ext[ext].readable);
    CHECK(by_ext[ext].writable);
  }
  CHECK(by_ext["blend"].readable);
  CHECK_FALSE(by_ext["blend"].writable);
}

TEST_CASE("write errors: unknown format, unwritable path, bad mesh", "[io]") {
  const Mesh m = octahedron();
  const auto message = [](auto&& f) {
    try {
      f();
    } catch (const grainshape::Error& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  using Catch::Matchers::Contains;
  CHECK_THROWS_AS(grainshape::write_mesh(temp("mesh.xyzzy"), m), grainshape::IOError);
  CHECK_THAT(message([&] { grainshape::write_mesh(temp("mesh.xyzzy"), m); }), Contains("mesh.xyzzy") && Contains("unknown"));
  CHECK_THAT(message([&] { grainshape::write_mesh(temp("mesh.blend"), m); }), Contains("read-only"));
  for (const char* file : {"/nonexistent_grainshape_dir/out.stl", "/nonexistent_grainshape_dir/out.glb"}) {
    CHECK_THROWS_AS(grainshape::write_mesh(file, m), grainshape::IOError);
    CHECK_THAT(message([&] { grainshape::write_mesh(file, m); }), Contains(file) && Contains("cannot open for writing"));
  }
  Mesh bad = m;
  bad.F(3, 1) = 6;
  CHECK_THROWS_AS(grainshape::write_mesh(temp("bad.obj"), bad), grainshape::InvalidInputError);
  CHECK_FALSE(fs::exists(temp("bad.obj")));
}

TEST_CASE("assimp scenes with several meshes become particles with node transforms applied", "[io]") {
  // A COLLADA file with one mesh instanced twice under translated nodes.
  const std::string path = temp("two_nodes.dae");
  write_text(path, R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tet" name="tet"><mesh>
      <source id="tet-pos"><float_array id="tet-pos-array" count="12">0 0 0 1 0 0 0 1 0 0 0 1</float_array>
        <technique_common><accessor source="#tet-pos-array" count="4" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="tet-vtx"><input semantic="POSITION" source="#tet-pos"/></vertices>
      <triangles count="4"><input semantic="VERTEX" source="#tet-vtx" offset="0"/><p>0 2 1 0 1 3 1 2 3 0 3 2</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="a" name="a"><matrix>1 0 0 10 0 1 0 0 0 0 1 0 0 0 0 1</matrix><instance_geometry url="#tet"/></node>
      <node id="b" name="b"><matrix>2 0 0 0 0 2 0 20 0 0 2 0 0 0 0 1</matrix><instance_geometry url="#tet"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)");
  const auto set = grainshape::read_particles(path);
  REQUIRE(set.size() == 2);
  for (const auto& p : set) {
    CHECK(p.mesh.num_vertices() == 4);
    CHECK(p.mesh.num_faces() == 4);
    CHECK(edges_not_in_two_faces(p.mesh) == 0);
  }
  const auto lo0 = set[0].mesh.V.colwise().minCoeff();
  const auto lo1 = set[1].mesh.V.colwise().minCoeff();
  const auto hi1 = set[1].mesh.V.colwise().maxCoeff();
  CHECK(lo0(0) == 10.0);
  CHECK(lo1(1) == 20.0);
  CHECK(hi1(0) == 2.0);
  CHECK(grainshape::read_mesh(path).num_faces() == 8);
}

TEST_CASE("shared data files read with the expected sizes", "[io]") {
  const fs::path dir = GRAINSHAPE_SHARED_DATA_DIR;
  if (!fs::is_directory(dir)) {
    WARN("shared data folder " << dir << " is absent; skipping");
    return;
  }
  const auto have = [&](const char* rel) {
    if (fs::exists(dir / rel)) return true;
    WARN((dir / rel) << " is absent; skipping it");
    return false;
  };
  if (have("shape/Torus_14400.stl")) {
    const Mesh m = grainshape::read_mesh((dir / "shape/Torus_14400.stl").string());
    CHECK(m.num_faces() == 14400);
    CHECK(m.num_vertices() == 7200);
    CHECK(edges_not_in_two_faces(m) == 0);
  }
  if (have("shape/sphere_ascii.stl")) {
    const Mesh m = grainshape::read_mesh((dir / "shape/sphere_ascii.stl").string());
    CHECK(m.num_faces() > 0);
    CHECK(m.num_vertices() == m.num_faces() / 2 + 2); // closed genus-0 surface: V - E + F = 2
    CHECK(edges_not_in_two_faces(m) == 0);
  }
  if (have("grains/stone_flake_1.ply")) {
    const Mesh m = grainshape::read_mesh((dir / "grains/stone_flake_1.ply").string());
    CHECK(m.num_vertices() == 75967);
    CHECK(m.num_faces() == 151930);
  }
  if (have("synthetic_grains/rock_000.ply")) {
    const Mesh m = grainshape::read_mesh((dir / "synthetic_grains/rock_000.ply").string());
    CHECK(m.num_vertices() == 40);
    CHECK(m.num_faces() == 76);
    CHECK(edges_not_in_two_faces(m) == 0);
  }
}

TEST_CASE("less common encodings: STL solids, CRLF, binary OFF, header-line OFF counts", "[io]") {
  const std::string tri = " facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n  endloop\n endfacet\n";
  const std::string stl = temp("two_solids.stl");
  write_text(stl, "solid one\n" + tri + "endsolid one\nSOLID two\n" + tri + tri + "ENDSOLID two\n");
  const auto set = grainshape::read_particles(stl);
  REQUIRE(set.size() == 2);
  CHECK(set[0].name == "one");
  CHECK(set[1].name == "two");
  CHECK(set[1].mesh.num_faces() == 2);
  CHECK(set[1].mesh.num_vertices() == 3);
  CHECK(grainshape::read_mesh(stl).num_vertices() == 3); // welded across solids too

  const std::string crlf = temp("crlf.ply");
  write_text(crlf, "ply\r\nformat ascii 1.0\r\nelement vertex 3\r\nproperty float x\r\nproperty float y\r\n"
                   "property float z\r\nelement face 1\r\nproperty list uchar int vertex_indices\r\nend_header\r\n"
                   "0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n");
  CHECK(grainshape::read_mesh(crlf).num_faces() == 1);

  std::string off = "OFF BINARY\n";
  const auto be32 = [&](std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) off += static_cast<char>((v >> s) & 0xff);
  };
  be32(3);
  be32(1);
  be32(0);
  for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) {
    std::uint32_t u = 0;
    std::memcpy(&u, &x, 4);
    be32(u);
  }
  for (std::uint32_t v : {3u, 0u, 1u, 2u, 0u}) be32(v);
  const std::string boff = temp("binary.off");
  write_text(boff, off);
  const Mesh b = grainshape::read_mesh(boff);
  CHECK(b.num_faces() == 1);
  CHECK(b.V(1, 0) == 1.0);

  const std::string counts = temp("counts_on_header.off");
  write_text(counts, "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 2 1 0\n");
  CHECK(grainshape::read_mesh(counts).F.row(0) == Eigen::RowVector3i(2, 1, 0));
}
