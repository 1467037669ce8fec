// remove_unreferenced and combine (core/remove_unreferenced.h, core/combine.h).
#include "grainshape/core/combine.h"
#include "grainshape/core/mass_properties.h"
#include "grainshape/core/primitives.h"
#include "grainshape/core/remove_unreferenced.h"

#include <catch2/catch.hpp>

using namespace grainshape;
using Catch::Matchers::WithinRel;

TEST_CASE("remove_unreferenced drops isolated vertices and renumbers faces", "[core][remove_unreferenced]") {
  const Mesh cube = box(1, 2, 3);
  // Isolated vertices before, between and after the cube's: the surface and its volume must not change.
  Mesh m;
  m.V.resize(cube.V.rows() + 3, 3);
  m.V.row(0) << 100, 100, 100;
  m.V.middleRows(1, 4) = cube.V.topRows(4);
  m.V.row(5) << -50, 0, 0;
  m.V.middleRows(6, cube.V.rows() - 4) = cube.V.bottomRows(cube.V.rows() - 4);
  m.V.row(m.V.rows() - 1) << 7, 7, 7;
  m.F = cube.F;
  for (Eigen::Index i = 0; i < m.F.size(); ++i) {
    int& v = m.F.data()[i];
    v = v < 4 ? v + 1 : v + 2;
  }
  CHECK(remove_unreferenced(m) == 3);
  CHECK(m.V == cube.V); // the kept vertices keep their order
  CHECK(m.F == cube.F);
  CHECK_THAT(signed_volume(m), WithinRel(6.0, 1e-14));
  CHECK(remove_unreferenced(m) == 0);
  Mesh points;
  points.V = cube.V;
  CHECK(remove_unreferenced(points) == 0); // no faces: left to the checks
  CHECK(points.V.rows() == cube.V.rows());
}

TEST_CASE("combine stacks meshes and offsets their faces", "[core][combine]") {
  Mesh a = box(1, 1, 1), b = icosphere(0.5, 2);
  b.V.col(0).array() += 3;
  const Mesh c = combine({a, b});
  CHECK(c.num_vertices() == a.num_vertices() + b.num_vertices());
  CHECK(c.num_faces() == a.num_faces() + b.num_faces());
  CHECK_THAT(signed_volume(c), WithinRel(signed_volume(a) + signed_volume(b), 1e-14));
  CHECK(c.F.bottomRows(b.num_faces()).minCoeff() == a.num_vertices());
  CHECK_FALSE(c.has_normals());
  CHECK(combine({}).num_vertices() == 0);
}
