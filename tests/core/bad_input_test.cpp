// The bad-input corpus tests/data/bad/ (made by scripts/make_bad_corpus.py): every read error is an
// IOError naming the file and the problem; degenerate but well-formed meshes read fine.
#include "grainshape/core/exceptions.h"
#include "grainshape/core/io.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

namespace {

std::string bad(const std::string& name) { return std::string(GRAINSHAPE_TEST_DATA_DIR) + "/bad/" + name; }

std::string read_error(const std::string& path) {
  try {
    grainshape::read_mesh(path);
  } catch (const grainshape::IOError& e) {
    return e.what();
  }
  return "no IOError";
}

} // namespace

TEST_CASE("bad input files are rejected with a one-line message naming file and problem", "[bad_input]") {
  struct Case {
    const char* file;
    const char* phrase;
  };
  const Case cases[] = {
      {"empty.stl", "empty file"},
      {"truncated_binary.stl", "truncated binary STL: header says 10 triangles, file holds 4"},
      {"garbage.bin.stl", "not a valid STL file"},
      {"garbage.obj", "not a text OBJ file"},
      {"/dev/null", "not a regular file"},
      {"missing_endloop.stl", "expected 'endloop'"},
      {"missing_endsolid.stl", "missing 'endsolid'"},
      {"malformed_number.stl", "malformed number '1.0.0'"},
      {"nan_coordinate.obj", "vertex 3 has a non-finite coordinate"},
      {"inf_coordinate.ply", "vertex 2 has a non-finite coordinate"},
      {"two_vertex_face.ply", "PLY face 0 has 2 vertices, needs at least 3"},
      {"huge_count.stl", "header claims 2000000000 triangles"},
      {"huge_count.ply", "declares 2000000000 'face' elements"},
      {"huge_count_binary.ply", "declares 2000000000 'face' elements"},
      {"huge_count.off", "2000000000 faces"},
      {"index_out_of_range.obj", "face index 9 out of range"},
      {"index_out_of_range.off", "refers to vertex 7, out of range"},
      {"no_faces.obj", "no triangles"},
      {"unknown_extension.xyzzy", "unknown file format"},
      // Fuzzed X3D files on which Debian's assimp 5.2 segfaults / double-frees: the forked reader turns
      // the crash into an IOError (under AddressSanitizer the child reports and exits instead).
      {"assimp_crash.x3d", "assimp"},
      {"assimp_double_free.x3d", "assimp"},
      {"truncated.glb", "truncated GLB: header says 804 bytes, file holds 402"},
      {"chunk_beyond_file.glb", "GLB chunk 0 length 1000000 runs past the end of the file"},
      {"accessor_out_of_bounds.glb", "accessors[0]: 9 elements of 12 bytes (stride 12) from byte 0 run past the end of bufferViews[0]"},
      {"index_out_of_range.glb", "index 8 at position 35 is out of range (8 vertices)"},
      {"missing_buffer.gltf", "buffers[0]: "},
      {"missing_vertices.3mf", "3MF object 1: mesh has triangles but no <vertices>"},
      {"not_a_3mf.3mf", "not a 3MF file: the zip archive has no 3D model part"},
      {"not_a_zip.3mf", "not a 3MF file: not a zip archive"},
      // Instancing bombs: a few KiB asking for billions of vertices are refused before flattening.
      {"component_bomb.3mf", "3MF build item 0: the build items expand (through components and repeated items) to "
                             "4000000000 vertices and triangles, more than the 8 the file stores plus 33554432"},
      {"claims_huge_entry.3mf", "corrupt zip archive: 3D/3dmodel.model claims 1073741824 compressed bytes, the archive holds 138"},
      {"instance_bomb.glb", "glTF: nodes[91] brings the mesh instances to 33856000 vertices and indices, more than the 6000 buffer bytes hold plus 33554432"},
      {"does_not_exist.stl", "file not found"},
      {"", "is a directory"},
  };
  for (const Case& c : cases) {
    const std::string path = c.file[0] == '/' ? std::string(c.file) : bad(c.file);
    INFO(path);
    REQUIRE_THROWS_AS(grainshape::read_mesh(path), grainshape::IOError);
    REQUIRE_THROWS_AS(grainshape::read_particles(path), grainshape::IOError);
    const std::string message = read_error(path);
    CHECK(message.rfind(path + ": ", 0) == 0); // starts with the file name as given
    CHECK_THAT(message, Catch::Matchers::Contains(c.phrase));
    CHECK(message.find('\n') == std::string::npos);
  }
}

TEST_CASE("degenerate but well-formed meshes read fine", "[bad_input]") {
  struct Case {
    const char* file;
    Eigen::Index vertices;
    Eigen::Index faces;
  };
  const Case cases[] = {
      {"single_triangle.stl", 3, 1},      {"collinear.obj", 3, 1},         {"duplicated_faces.obj", 4, 6},
      {"inverted_orientation.obj", 4, 4}, {"nested_shells.obj", 16, 24},   {"open_mesh.obj", 8, 10},
      {"non_manifold_edge.obj", 5, 3},
      // Found by fuzzing: a binary element of 2^63 - 1 entries without properties holds no bytes and
      // is skipped (the reader used to loop over every entry).
      {"zero_property_element.ply", 3, 1},
  };
  for (const Case& c : cases) {
    INFO(c.file);
    grainshape::Mesh m;
    REQUIRE_NOTHROW(m = grainshape::read_mesh(bad(c.file)));
    CHECK(m.num_vertices() == c.vertices);
    CHECK(m.num_faces() == c.faces);
  }
  // The inverted tetrahedron keeps the file's (inward) orientation: the reader does not repair.
  const auto tet = grainshape::read_mesh(bad("inverted_orientation.obj"));
  CHECK(tet.F.row(0) == Eigen::RowVector3i(0, 1, 2));
}
