// The export target registry (targets.h): names, kinds and suffixes, and write_export giving the same
// bytes and report as the per-engine writer it dispatches to.
#include "grainshape/core/exceptions.h"
#include "grainshape/core/mass_properties.h"
#include "grainshape/core/primitives.h"
#include "grainshape/core/transforms.h"
#include "grainshape/export/abaqus.h"
#include "grainshape/export/blazedem.h"
#include "grainshape/export/edem.h"
#include "grainshape/export/lammps.h"
#include "grainshape/export/liggghts.h"
#include "grainshape/export/lmgc90.h"
#include "grainshape/export/mercurydpm.h"
#include "grainshape/export/pfc.h"
#include "grainshape/export/targets.h"
#include "grainshape/export/threedec.h"
#include "grainshape/export/vtk.h"
#include "grainshape/export/yade.h"
#include "test_common.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <functional>
#include <map>

using namespace grainshape;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

ParticleSet two_meshes() { return {test::particle(test::rotated_box(), "box"), test::particle(ellipsoid(1.5, 1, 0.7, 2), "ell")}; }
ClumpSet two_clumps() { return {test::clump_a(), test::clump_b()}; }

/// Every file of a report (directories: every file inside) with its bytes.
std::map<std::string, std::string> contents(const ExportReport& r) {
  std::map<std::string, std::string> m;
  for (const std::string& f : r.files) {
    if (std::filesystem::is_directory(f)) {
      for (const auto& e : std::filesystem::recursive_directory_iterator(f))
        if (e.is_regular_file()) m[e.path().string()] = test::slurp(e.path().string());
    } else {
      m[f] = test::slurp(f);
    }
  }
  return m;
}

/// The writer called directly, then write_export into the same path: same files, bytes and report.
void same_as_direct(const std::string& target, const ParticleSet& ps, const ClumpSet& cs, const std::string& path,
                    const ExportOptions& eo, const ExportTargetOptions& to,
                    const std::function<ExportReport()>& direct) {
  INFO("target " << target);
  const ExportReport a = direct();
  const std::map<std::string, std::string> bytes_a = contents(a);
  for (const std::string& f : a.files) std::filesystem::remove_all(f);
  const ExportReport b = write_export(target, ps, cs, path, eo, to);
  const std::map<std::string, std::string> bytes_b = contents(b);
  CHECK(a.files == b.files);
  CHECK(a.warnings == b.warnings);
  REQUIRE(!bytes_a.empty());
  CHECK(bytes_a == bytes_b);
  REQUIRE(a.particles.size() == b.particles.size());
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    CHECK(a.particles[i].name == b.particles[i].name);
    CHECK(a.particles[i].volume == b.particles[i].volume);
    CHECK(a.particles[i].mass == b.particles[i].mass);
    CHECK(a.particles[i].elements == b.particles[i].elements);
    CHECK(a.particles[i].pose.rotation == b.particles[i].pose.rotation);
    CHECK(a.particles[i].pose.translation == b.particles[i].pose.translation);
  }
}

} // namespace

TEST_CASE("export registry: names, kinds and suffixes in the documented order", "[export][targets]") {
  const std::vector<ExportTarget>& t = export_targets();
  const std::vector<std::string> names = {"yade-clumps", "yade-polyhedra", "yade-potential-block", "yade-potential-particle",
                                          "yade-levelset", "lammps",     "liggghts",             "pfc",
                                          "edem",        "mercurydpm",     "lmgc90",               "blazedem",
                                          "3dec",        "abaqus",         "vtk"};
  REQUIRE(t.size() == names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    CHECK(t[i].name == names[i]);
    CHECK(t[i].write != nullptr);
    CHECK_FALSE(t[i].suffix.empty());
    CHECK_FALSE(t[i].description.empty());
    CHECK((t[i].takes_meshes || t[i].takes_clumps));
    CHECK(find_export_target(names[i]) == &t[i]);
  }
  CHECK(export_target("lammps").suffix == ".mol");
  CHECK(export_target("abaqus").suffix == ".inp");
  CHECK(export_target("mercurydpm").suffix == "_mercurydpm");
  CHECK((export_target("vtk").takes_meshes && export_target("vtk").takes_clumps));
  CHECK((export_target("pfc").takes_clumps && !export_target("pfc").takes_meshes));
  CHECK((export_target("3dec").takes_meshes && !export_target("3dec").takes_clumps));
  CHECK((export_target("yade-levelset").takes_meshes && !export_target("yade-levelset").takes_clumps));
  CHECK(export_target("yade-levelset").suffix == "_yade_levelset.py");
  CHECK(export_target_names().rfind("yade-clumps, yade-polyhedra, ", 0) == 0);
  CHECK(find_export_target("nowhere") == nullptr);
  REQUIRE_THROWS_AS(export_target("nowhere"), InvalidInputError);
  CHECK(export_clumps_path("out/grains.vtk") == "out/grains_clumps.vtk");
}

TEST_CASE("write_export: the bytes of each clump writer", "[export][targets]") {
  const std::string dir = test::scratch("targets_clumps");
  const ClumpSet cs = two_clumps();
  ExportOptions eo = test::si(2650);
  eo.input_unit = LengthUnit::Millimetre;
  eo.name = "rock";
  ExportTargetOptions to;
  const std::map<std::string, std::function<ExportReport(const std::string&)>> direct = {
      {"yade-clumps", [&](const std::string& p) { return write_yade_text_clumps(cs, p, eo); }},
      {"lammps", [&](const std::string& p) { return write_lammps_molecules(cs, p, eo, to.lammps); }},
      {"liggghts", [&](const std::string& p) { return write_liggghts_multisphere(cs, p, eo, to.liggghts); }},
      {"pfc", [&](const std::string& p) { return write_pfc_clump_templates(cs, p, eo); }},
      {"edem", [&](const std::string& p) { return write_edem_csv(cs, p, eo); }},
      {"mercurydpm", [&](const std::string& p) { return write_mercurydpm_clumps(cs, p, eo); }},
      {"vtk", [&](const std::string& p) { return write_vtk_clumps(cs, p, eo); }},
  };
  for (const ExportTarget& t : export_targets()) {
    if (!t.takes_clumps) continue;
    REQUIRE(direct.count(t.name) == 1);
    const std::string path = dir + "/c" + t.suffix;
    same_as_direct(t.name, {}, cs, path, eo, to, [&] { return direct.at(t.name)(path); });
  }
}

TEST_CASE("write_export: the bytes of each mesh writer", "[export][targets]") {
  const std::string dir = test::scratch("targets_meshes");
  const ParticleSet ps = two_meshes();
  ExportOptions eo = test::si(2.65e-9);
  eo.input_unit = LengthUnit::Millimetre;
  eo.output_unit = LengthUnit::Millimetre;
  eo.original_pose = GENERATE(false, true);
  ExportTargetOptions to;
  to.potential.r_fraction = 0.4;
  to.levelset.grid.cells_per_d_eq = 6;
  to.levelset.surface_nodes = 50;
  const std::map<std::string, std::function<ExportReport(const std::string&)>> direct = {
      {"yade-polyhedra", [&](const std::string& p) { return write_yade_polyhedra(ps, p, eo); }},
      {"yade-potential-block", [&](const std::string& p) { return write_yade_potential_blocks(ps, p, eo, to.potential); }},
      {"yade-potential-particle", [&](const std::string& p) { return write_yade_potential_particles(ps, p, eo, to.potential); }},
      {"yade-levelset", [&](const std::string& p) { return write_yade_levelset(ps, p, eo, to.levelset); }},
      {"lmgc90", [&](const std::string& p) { return write_lmgc90_script(ps, p, eo); }},
      {"blazedem", [&](const std::string& p) { return write_blazedem_pobj(ps, p, eo); }},
      {"3dec", [&](const std::string& p) { return write_3dec_blocks(ps, p, eo); }},
      {"vtk", [&](const std::string& p) { return write_vtk_polydata(ps, p, eo); }},
  };
  for (const ExportTarget& t : export_targets()) {
    if (!t.takes_meshes || t.name == "abaqus") continue;
    REQUIRE(direct.count(t.name) == 1);
    const std::string path = dir + "/m" + t.suffix;
    same_as_direct(t.name, ps, {}, path, eo, to, [&] { return direct.at(t.name)(path); });
  }
}

TEST_CASE("write_export abaqus: Mesh_3 in the principal frame, one numbered .inp per particle, pose back",
          "[export][targets][abaqus]") {
  const std::string dir = test::scratch("targets_abaqus");
  const ParticleSet ps = {test::particle(test::rotated_box(), "box"), test::particle(box(1, 1, 2), "b2")};
  ExportOptions eo = test::si(2650);
  eo.input_unit = LengthUnit::Millimetre; // scale 1e-3 into the pose's translation
  ExportTargetOptions to;
  to.tetrahedra.element_size = 0.6;
  to.abaqus.element = AbaqusElement::C3D10;
  to.abaqus.young_modulus = 7e10;
  to.abaqus.poisson_ratio = 0.25;
  const std::string path = dir + "/grains.inp";
  same_as_direct("abaqus", ps, {}, path, eo, to, [&] {
    ExportReport all;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      ExportOptions one = eo;
      one.name = eo.name + "_" + std::to_string(i + 1);
      PrincipalPose pp;
      const TetrahedralMesh tets = tetrahedralise(to_principal_axes(ps[i].mesh, &pp), to.tetrahedra);
      ExportReport r = write_abaqus_inp(tets, dir + "/grains_" + std::to_string(i + 1) + ".inp", one, to.abaqus);
      r.particles[0].pose.rotation = pp.rotation.transpose();
      r.particles[0].pose.translation = pp.translation * 1e-3;
      all.particles.push_back(r.particles[0]);
      all.files.push_back(r.files[0]);
    }
    return all;
  });
  const ExportReport r = write_export("abaqus", ps, {}, path, eo, to);
  REQUIRE(r.files == std::vector<std::string>{dir + "/grains_1.inp", dir + "/grains_2.inp"});
  REQUIRE(r.particles.size() == 2);
  CHECK(r.particles[0].name == "GRAIN_1"); // Abaqus sets are upper case
  // The rotated box's centroid is (5, −3, 2) mm; its volume 6 mm³ = 6e-9 m³ (straight-sided tetrahedra of a box: exact).
  CHECK_THAT(r.particles[0].pose.translation(0), WithinAbs(5e-3, 1e-15));
  CHECK_THAT(r.particles[0].pose.translation(1), WithinAbs(-3e-3, 1e-15));
  CHECK_THAT(r.particles[0].pose.translation(2), WithinAbs(2e-3, 1e-15));
  CHECK_THAT(r.particles[0].volume, WithinRel(6e-9, 1e-9));
  CHECK_THAT(r.particles[1].volume, WithinRel(2e-9, 1e-9));
  // The rotation back is the box's orientation: its columns are the box axes, longest (z, 3) first.
  const Eigen::Matrix3d R = r.particles[0].pose.rotation;
  CHECK_THAT(std::abs(R.col(0).dot(test::oblique_rotation().col(2))), WithinAbs(1, 1e-9));
  CHECK_THAT(std::abs(R.col(2).dot(test::oblique_rotation().col(1))), WithinAbs(1, 1e-9));
  // Written where it is with original_pose: identity pose, the same volume.
  eo.original_pose = true;
  const ExportReport o = write_export("abaqus", {ps[0]}, {}, dir + "/one.inp", eo, to);
  REQUIRE(o.files == std::vector<std::string>{dir + "/one.inp"});
  CHECK(o.particles[0].name == "GRAIN");
  CHECK(o.particles[0].pose.rotation == Eigen::Matrix3d::Identity());
  CHECK(o.particles[0].pose.translation == Eigen::Vector3d::Zero());
  CHECK_THAT(o.particles[0].volume, WithinRel(6e-9, 1e-9));
}

TEST_CASE("write_export vtk: meshes and clumps together, clumps beside the meshes", "[export][targets][vtk]") {
  const std::string dir = test::scratch("targets_vtk");
  const ParticleSet ps = two_meshes();
  const ClumpSet cs = two_clumps();
  const ExportOptions eo = test::si();
  const ExportReport r = write_export("vtk", ps, cs, dir + "/all.vtk", eo);
  REQUIRE(r.files == std::vector<std::string>{dir + "/all.vtk", dir + "/all_clumps.vtk"});
  REQUIRE(r.particles.size() == 4);
  CHECK_THAT(r.particles[0].volume, WithinRel(6.0, 1e-12)); // the box first, then the ellipsoid, then the clumps
  CHECK(r.particles[2].elements == 3);
  CHECK(test::slurp(dir + "/all_clumps.vtk") == test::slurp(write_vtk_clumps(cs, dir + "/c.vtk", eo).files[0]));
  CHECK(test::slurp(dir + "/all.vtk") == test::slurp(write_vtk_polydata(ps, dir + "/m.vtk", eo).files[0]));
}

TEST_CASE("write_export: unknown targets, wrong kinds and empty input are refused", "[export][targets]") {
  const std::string dir = test::scratch("targets_errors");
  const ExportOptions eo = test::si();
  REQUIRE_THROWS_AS(write_export("nowhere", two_meshes(), {}, dir + "/x", eo), InvalidInputError);
  REQUIRE_THROWS_AS(write_export("lammps", two_meshes(), {}, dir + "/x.mol", eo), InvalidInputError);
  REQUIRE_THROWS_AS(write_export("yade-polyhedra", {}, two_clumps(), dir + "/x.txt", eo), InvalidInputError);
  REQUIRE_THROWS_AS(write_export("abaqus", {}, {}, dir + "/x.inp", eo), InvalidInputError);
  REQUIRE_THROWS_AS(write_export("vtk", {}, {}, dir + "/x.vtk", eo), InvalidInputError);
  CHECK(std::filesystem::is_empty(dir));
}
