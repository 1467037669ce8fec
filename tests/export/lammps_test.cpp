// LAMMPS molecule file: header (value first), exact union mass and principal inertia with zero products,
// per-atom masses adding up to the exact mass, diameters; read back.
#include "grainshape/clump/union_properties.h"
#include "grainshape/export/lammps.h"
#include "test_common.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <numbers>
#include <sstream>

using namespace grainshape;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("LAMMPS molecule of clump A", "[export][lammps]") {
  const std::string path = test::scratch("lammps") + "/a.mol";
  const ExportReport r = write_lammps_molecules({test::clump_a()}, path, test::si(1));
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  CHECK_THAT(ss.str(), Contains("\n3 atoms\n"));
  CHECK_THAT(ss.str(), Contains(" 0 0 0 inertia\n"));
  const LammpsMolecule m = read_lammps_molecule(path);
  CHECK_THAT(m.mass, WithinRel(19 * std::numbers::pi / 6, 1e-12));
  CHECK_THAT(m.sphere_masses.sum(), WithinRel(m.mass, 1e-14));
  CHECK_THAT(m.inertia(0), WithinRel(331 * std::numbers::pi / 240, 1e-10));
  CHECK_THAT(m.inertia(1), WithinRel(1877 * std::numbers::pi / 480, 1e-10));
  CHECK(m.inertia.tail<3>().isZero());
  CHECK(m.com.isZero());
  CHECK_THAT(m.clump.radii(0), WithinRel(1.0, 1e-15));
  CHECK(r.files == std::vector<std::string>{path});
}

TEST_CASE("LAMMPS: several clumps give numbered files, mm input scales", "[export][lammps]") {
  ExportOptions o = test::si(2650);
  o.input_unit = LengthUnit::Millimetre;
  const std::string dir = test::scratch("lammps2");
  const ExportReport r = write_lammps_molecules({test::clump_a(), test::clump_b()}, dir + "/c.mol", o);
  REQUIRE(r.files.size() == 2);
  CHECK(r.files[1] == dir + "/c_2.mol");
  const LammpsMolecule b = read_lammps_molecule(r.files[1]);
  CHECK_THAT(b.mass, WithinRel(2650 * 6.347874e-9, 1e-6));
  CHECK_THAT(b.clump.radii.maxCoeff(), WithinRel(1e-3, 1e-14));
  CHECK_THAT(lammps_commands(r, o), Contains("molecule grain_2 c_2.mol"));
  CHECK_THAT(lammps_commands(r, o), Contains("reinit no"));
  CHECK_THAT(lammps_commands(r, o), Contains("# molecule grainshape_set c_1.mol c_2.mol"));
}

TEST_CASE("LAMMPS: the atoms' mass centre is the union's centroid (gravity is applied per atom)", "[export][lammps]") {
  // Clump B: the sphere-volume shares put the mass centre at the sphere-sum centroid, 0.05 length units
  // from the union's; the written masses move it to the union's centroid (the origin of the file).
  const std::string path = test::scratch("lammps3") + "/b.mol";
  const ExportReport r = write_lammps_molecules({test::clump_b()}, path, test::si(2650));
  CHECK(r.warnings.empty());
  const LammpsMolecule m = read_lammps_molecule(path);
  CHECK_THAT(m.sphere_masses.sum(), WithinRel(m.mass, 1e-14));
  CHECK((m.sphere_masses.array() > 0).all());
  const Eigen::Vector3d first = m.clump.centres.transpose() * m.sphere_masses;
  CHECK_THAT(first.norm() / m.mass, WithinAbs(0.0, 1e-15));
  // Without the correction the offset would be the volume-weighted centre of the spheres.
  Eigen::Vector3d sum_centre = Eigen::Vector3d::Zero();
  double w = 0;
  for (Eigen::Index s = 0; s < m.clump.size(); ++s) {
    const double v = std::pow(m.clump.radii(s), 3);
    sum_centre += v * m.clump.centres.row(s).transpose();
    w += v;
  }
  CHECK(sum_centre.norm() / w > 0.01);
  // Clump A (collinear centres, symmetric): the volume shares already balance, and stay.
  const LammpsMolecule a = read_lammps_molecule((write_lammps_molecules({test::clump_a()}, path, test::si(1)), path));
  CHECK_THAT(a.sphere_masses(0), WithinRel(a.mass / 3, 1e-12));
}
