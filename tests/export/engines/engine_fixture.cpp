// Writes one engine test case: the exported file(s) and expected.txt ("key value" lines with our numbers:
// exact union / divergence-theorem / tetrahedra values). run_engine.py loads the files into the real
// program and compares. Usage: grainshape_export_engine_fixture CASE WORKDIR
#include "grainshape/clump/generate_clump.h"
#include "grainshape/clump/union_properties.h"
#include "grainshape/core/convex_hull.h"
#include "grainshape/core/io.h"
#include "grainshape/core/mass_properties.h"
#include "grainshape/core/primitives.h"
#include "grainshape/core/transforms.h"
#include "grainshape/export/abaqus.h"
#include "grainshape/export/lammps.h"
#include "grainshape/export/liggghts.h"
#include "grainshape/export/vtk.h"
#include "grainshape/export/yade.h"
#include "grainshape/export/yade_levelset.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>
#include <optional>
#include <string>

using namespace grainshape;

namespace {

Clump clump_a() {
  Clump c;
  for (int i = 0; i < 3; ++i) c.add(Eigen::Vector3d(i, 0, 0), 1.0);
  return c;
}
Clump clump_b() {
  Clump c;
  c.add(Eigen::Vector3d(0, 0, 0), 1.0);
  c.add(Eigen::Vector3d(1, 0, 0), 0.8);
  c.add(Eigen::Vector3d(0, 1.2, 0.3), 0.6);
  return c;
}
// A 2 × 1 × 3 box turned about an oblique axis and moved away from the origin.
Mesh rotated_box() {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  return transformed(box(2, 1, 3), R, Eigen::Vector3d(5, -3, 2));
}

struct Expected {
  std::map<std::string, double> values;
  void set(const std::string& k, double v) { values[k] = v; }
  void write(const std::filesystem::path& dir) const {
    std::ofstream o(dir / "expected.txt");
    for (const auto& [k, v] : values) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", v);
      o << k << ' ' << buf << '\n';
    }
  }
};

void moments(Expected& e, const std::string& prefix, const Eigen::Vector3d& m) {
  e.set(prefix + "1", m(0));
  e.set(prefix + "2", m(1));
  e.set(prefix + "3", m(2));
}

// Bundled grains (examples/grains) and the shared sample (../shared/data), when present.
const std::string examples_dir = GRAINSHAPE_EXAMPLES_DIR;
// GRAINSHAPE_SHARED_DATA_DIR in the environment overrides the configured folder (to check the skip).
const std::string shared_dir =
    std::getenv("GRAINSHAPE_SHARED_DATA_DIR") ? std::getenv("GRAINSHAPE_SHARED_DATA_DIR") : GRAINSHAPE_SHARED_DATA_DIR;
constexpr int skip_code = 4; // ctest SKIP_RETURN_CODE, passed on by run_engine.py

// The level-set case's grain: "rock" (bundled rock_000.ply, convex), "sh" (the shared sample's
// non-convex sh_grain_000.ply) or "ellipsoid" (semi-axes 1, 0.6, 0.4 built in code); std::nullopt when
// the shared sample is absent.
std::optional<Mesh> levelset_grain(const std::string& which) {
  if (which == "rock") return read_mesh(examples_dir + "/rock_000.ply");
  if (which == "ellipsoid") return ellipsoid(1, 0.6, 0.4, 4);
  const std::string f = shared_dir + "/synthetic_grains/sh_grain_000.ply";
  if (!std::filesystem::exists(f)) return std::nullopt;
  return read_mesh(f);
}

// The grains of the deposition cases: three bundled rocks (convex; mm), and their clumps.
ParticleSet deposit_grains() {
  ParticleSet ps;
  for (int k = 0; k < 3; ++k)
    ps.push_back(
        Particle{"", "rock_00" + std::to_string(k), read_mesh(examples_dir + "/rock_00" + std::to_string(k) + ".ply")});
  return ps;
}
ClumpSet deposit_clumps() {
  ClumpSet cs;
  for (const Particle& p : deposit_grains()) cs.push_back(generate_clump(p.mesh, ClumpMethod::FerellecMcDowell, 12));
  return cs;
}

// Inertia tensor of a clump about its sphere-sum centroid (YADE's clump centre), from the exact union.
Eigen::Matrix3d yade_clump_tensor(const Clump& k, const UnionProperties& u) {
  Eigen::Vector3d sc = Eigen::Vector3d::Zero();
  double w = 0;
  for (Eigen::Index s = 0; s < k.size(); ++s) {
    const double v = std::pow(k.radii(s), 3);
    sc += v * k.centres.row(s).transpose();
    w += v;
  }
  sc /= w;
  const Eigen::Vector3d d = sc - u.centroid;
  return u.inertia + u.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

ExportOptions si(double density) {
  ExportOptions o;
  o.input_unit = LengthUnit::Metre;
  o.density = density;
  return o;
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: grainshape_export_engine_fixture CASE WORKDIR\n";
    return 1;
  }
  const std::string c = argv[1];
  const std::filesystem::path dir = argv[2];
  std::filesystem::create_directories(dir);
  Expected e;
  const double rho = 2650;
  try {
    if (c == "clumps_A" || c == "clumps_B" || c == "script_A" || c == "script_B") {
      const Clump k = (c.back() == 'A') ? clump_a() : clump_b();
      const UnionProperties u = union_properties(k, {rho});
      double sum = 0;
      for (Eigen::Index s = 0; s < k.size(); ++s) sum += 4.0 / 3 * std::numbers::pi * std::pow(k.radii(s), 3);
      ExportOptions o = si(rho);
      if (c.rfind("clumps", 0) == 0) {
        write_yade_text_clumps({k}, (dir / "clumps.txt").string(), o);
      } else {
        write_yade_clump_script({k}, (dir / "clumps.py").string(), o);
        // YADE's clump centre is the sphere-sum centroid: our inertia about it (parallel-axis shift).
        Eigen::Vector3d sc = Eigen::Vector3d::Zero();
        double w = 0;
        for (Eigen::Index s = 0; s < k.size(); ++s) {
          const double v = std::pow(k.radii(s), 3);
          sc += v * k.centres.row(s).transpose();
          w += v;
        }
        sc /= w;
        const Eigen::Vector3d d = sc - u.centroid;
        const Eigen::Matrix3d J = u.inertia + u.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
        Eigen::Vector3d m;
        Eigen::Matrix3d axes;
        principal_frame(J, m, axes);
        moments(e, "shifted_moment", m);
      }
      e.set("union_mass", u.mass);
      e.set("sphere_sum_mass", rho * sum);
      moments(e, "moment", u.principal_moments);
    } else if (c == "polyhedra_box" || c == "polyhedra_torus_hull") {
      const Mesh m = c == "polyhedra_box" ? rotated_box() : torus(3, 1, 48, 16);
      const ExportReport r = write_yade_polyhedra({Particle{"", "p", m}}, (dir / "polyhedra.txt").string(), si(rho));
      const MassProperties ref =
          mass_properties(c == "polyhedra_box" ? m : convex_hull(m).mesh, MassPropertiesOptions{Arithmetic::Exact, rho});
      e.set("volume", ref.volume);
      e.set("mass", ref.mass);
      e.set("warnings", static_cast<double>(r.warnings.size()));
      moments(e, "moment", ref.principal_moments);
    } else if (c == "molecule_A" || c == "molecule_B" || c == "molecule_B_mm") {
      const Clump k = c == "molecule_A" ? clump_a() : clump_b();
      ExportOptions o = si(rho);
      if (c == "molecule_B_mm") o.input_unit = LengthUnit::Millimetre;
      const double s = length_scale(o);
      Clump ks = k;
      ks.centres *= s;
      ks.radii *= s;
      const UnionProperties u = union_properties(ks, {rho});
      write_lammps_molecules({k}, (dir / "clump.mol").string(), o);
      e.set("mass", u.mass);
      e.set("length_scale", s);
      moments(e, "moment", u.principal_moments);
    } else if (c == "multisphere_A_mc" || c == "multisphere_B_mc" || c == "multisphere_B_exact") {
      const Clump k = c.find("_A_") != std::string::npos ? clump_a() : clump_b();
      const UnionProperties u = union_properties(k, {rho});
      LiggghtsOptions l;
      l.exact = c.find("exact") != std::string::npos;
      l.ntry = 10'000'000;
      write_liggghts_multisphere({k}, (dir / "clump.multisphere").string(), si(rho), l);
      e.set("mass", u.mass);
      moments(e, "moment", u.principal_moments);
    } else if (c == "polydata_box" || c == "polydata_torus") {
      const Mesh m = c == "polydata_box" ? rotated_box() : torus(3, 1, 120, 40);
      write_vtk_polydata({Particle{"", "p", m}}, (dir / "mesh.vtk").string(), si(rho));
      const MassProperties p = mass_properties(m, MassPropertiesOptions{Arithmetic::Exact, rho});
      e.set("volume", p.volume);
      e.set("area", p.surface_area);
    } else if (c == "clump_points") {
      const ClumpSet set{clump_a(), clump_b()};
      write_vtk_clumps(set, (dir / "clumps.vtk").string(), si(rho));
      e.set("points", 6);
      e.set("radius_sum", 3 * 1.0 + 1.0 + 0.8 + 0.6);
      e.set("clump_id_sum", 3);
    } else if (c == "c3d4_box" || c == "c3d10_box" || c == "c3d4_ellipsoid") {
      const Mesh surface = c == "c3d4_ellipsoid" ? ellipsoid(2, 1, 0.5, 3) : box(2, 1, 3);
      TetrahedralMeshOptions to;
      to.element_size = c == "c3d4_ellipsoid" ? 0.4 : 0.6;
      const TetrahedralMesh t = tetrahedralise(surface, to);
      AbaqusOptions ao;
      ao.element = c == "c3d10_box" ? AbaqusElement::C3D10 : AbaqusElement::C3D4;
      ao.young_modulus = 1e9;
      ao.poisson_ratio = 0.3;
      const ExportReport r = write_abaqus_inp(t, (dir / "mesh.inp").string(), si(rho), ao);
      e.set("volume", r.particles[0].volume);
      e.set("mass", r.particles[0].mass);
      e.set("surface_volume", signed_volume(surface));
      e.set("elements", static_cast<double>(t.T.rows()));
    } else if (c.rfind("levelset_", 0) == 0 && c != "levelset_drop") {
      // levelset_<grain>_c<cells per d_eq>: one grain in mm, written in metres.
      const auto under = c.find("_c", 9);
      const std::optional<Mesh> m = levelset_grain(c.substr(9, under - 9));
      if (!m) {
        std::cout << "SKIP: the shared sample is absent (" << shared_dir << ")\n";
        return skip_code;
      }
      ExportOptions o = si(rho);
      o.input_unit = LengthUnit::Millimetre;
      YadeLevelSetOptions l;
      l.grid.cells_per_d_eq = std::stod(c.substr(under + 2));
      const std::string script = (dir / "levelset.py").string();
      const ExportReport r = write_yade_levelset({Particle{"", "g", *m}}, script, o, l);
      const YadeLevelSetGrain g = read_yade_levelset(script).at(0);
      const LevelSetGridProperties gp = yade_levelset_grid_properties(g.grid, g.smear_coeff);
      Eigen::Vector3d gm;
      Eigen::Matrix3d ga;
      principal_frame(gp.inertia, gm, ga);
      e.set("volume", r.particles[0].volume);
      e.set("mass", r.particles[0].mass);
      moments(e, "moment", r.particles[0].principal_moments / rho); // geometric (unit density), as YADE's inertia()
      moments(e, "state_moment", r.particles[0].principal_moments);
      e.set("grid_volume", gp.volume);
      moments(e, "grid_centroid", gp.centroid);
      moments(e, "grid_diagonal", gp.inertia.diagonal());
      e.set("spacing", g.grid.spacing);
      e.set("d_eq", std::cbrt(6 * r.particles[0].volume / std::numbers::pi));
      e.set("surface_nodes", g.surface_nodes);
    } else if (c == "deposit_clumps" || c == "deposit_molecules" || c == "deposit_multisphere") {
      // Gravity deposition of the clumps of three rocks (mm in, m out): per body mass, moments, the
      // largest distance from the centroid to a sphere's far side (to size the box), our mass total.
      ExportOptions o = si(rho);
      o.input_unit = LengthUnit::Millimetre;
      const ClumpSet cs = deposit_clumps();
      ExportReport r;
      if (c == "deposit_clumps") r = write_yade_clump_script(cs, (dir / "clumps.py").string(), o);
      if (c == "deposit_molecules") r = write_lammps_molecules(cs, (dir / "clump.mol").string(), o);
      if (c == "deposit_multisphere") r = write_liggghts_multisphere(cs, (dir / "clump.multisphere").string(), o);
      double mass = 0, radius = 0;
      for (std::size_t k = 0; k < cs.size(); ++k) {
        Clump m = cs[k];
        m.centres *= 1e-3;
        m.radii *= 1e-3;
        const UnionProperties u = union_properties(m, {rho});
        mass += u.mass;
        const std::string n = std::to_string(k);
        e.set("mass" + n, u.mass);
        moments(e, "moment" + n + "_", u.principal_moments);
        e.set("yade_trace" + n, yade_clump_tensor(m, u).trace());
        e.set("spheres" + n, static_cast<double>(m.size()));
        for (Eigen::Index s = 0; s < m.size(); ++s)
          radius = std::max(radius, (m.centres.row(s).transpose() - u.centroid).norm() + m.radii(s));
        e.set("min_radius" + n, m.radii.minCoeff());
      }
      e.set("total_mass", mass);
      e.set("bodies", static_cast<double>(cs.size()));
      e.set("radius", radius);
      e.set("files", static_cast<double>(r.files.size()));
    } else if (c == "deposit_polyhedra" || c == "deposit_potential_particles") {
      ExportOptions o = si(rho);
      o.input_unit = LengthUnit::Metre; // metre grains: the volumetric law allows a longer time step
      const ParticleSet ps = deposit_grains();
      const ExportReport r = c == "deposit_polyhedra" ? write_yade_polyhedra(ps, (dir / "polyhedra.txt").string(), o)
                                                      : write_yade_potential_particles(ps, (dir / "pp.py").string(), o);
      double mass = 0, radius = 0;
      for (std::size_t k = 0; k < ps.size(); ++k) {
        const std::string n = std::to_string(k);
        mass += r.particles[k].mass;
        e.set("mass" + n, r.particles[k].mass);
        moments(e, "moment" + n + "_", r.particles[k].principal_moments);
        const Mesh& w = ps[k].mesh;
        const Eigen::RowVector3d centroid = mass_properties(w).centroid.transpose();
        radius = std::max(radius, (w.V.rowwise() - centroid).rowwise().norm().maxCoeff());
      }
      e.set("total_mass", mass);
      e.set("bodies", static_cast<double>(ps.size()));
      e.set("radius", radius);
    } else if (c == "levelset_drop") {
      // Three grains (bundled rocks and an ellipsoid, mm) for a gravity deposition onto a box floor.
      ExportOptions o = si(rho);
      o.input_unit = LengthUnit::Millimetre;
      o.original_pose = false;
      YadeLevelSetOptions l;
      l.grid.cells_per_d_eq = 12;
      const ParticleSet ps{Particle{"", "a", read_mesh(examples_dir + "/rock_000.ply")},
                           Particle{"", "b", read_mesh(examples_dir + "/rock_001.ply")},
                           Particle{"", "c", ellipsoid(1, 0.6, 0.4, 3)}};
      const ExportReport r = write_yade_levelset(ps, (dir / "levelset.py").string(), o, l);
      double mass = 0, radius = 0;
      for (std::size_t k = 0; k < r.particles.size(); ++k) {
        mass += r.particles[k].mass;
        e.set("mass" + std::to_string(k), r.particles[k].mass);
        moments(e, "moment" + std::to_string(k) + "_", r.particles[k].principal_moments);
        const Mesh w = scaled(ps[k].mesh, 1e-3);
        const Eigen::RowVector3d centroid = mass_properties(w).centroid.transpose();
        radius = std::max(radius, (w.V.rowwise() - centroid).rowwise().norm().maxCoeff());
      }
      e.set("total_mass", mass);
      e.set("bodies", static_cast<double>(r.particles.size()));
      e.set("radius", radius);
    } else {
      std::cerr << "unknown case " << c << '\n';
      return 1;
    }
  } catch (const std::exception& ex) {
    std::cerr << "grainshape_export_engine_fixture: " << c << ": " << ex.what() << '\n';
    return 1;
  }
  e.write(dir);
  return 0;
}
