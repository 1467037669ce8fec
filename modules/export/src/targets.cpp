#include "grainshape/export/targets.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/core/transforms.h"
#include "grainshape/export/blazedem.h"
#include "grainshape/export/edem.h"
#include "grainshape/export/lmgc90.h"
#include "grainshape/export/mercurydpm.h"
#include "grainshape/export/pfc.h"
#include "grainshape/export/threedec.h"
#include "grainshape/export/vtk.h"

#include "internal/paths.h"

#include <filesystem>

namespace grainshape {
namespace {

using Ps = ParticleSet;
using Cs = ClumpSet;
using Eto = ExportTargetOptions;

/// Abaqus: one .inp per particle, meshed (Mesh_3) in the principal frame unless original_pose; the pose
/// back is that of to_principal_axes, scaled to the output unit (export_options.h's convention).
ExportReport write_abaqus(const Ps& ps, const Cs&, const std::string& path, const ExportOptions& eo, const Eto& to) {
  ExportReport all;
  const double scale = length_scale(eo);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    PrincipalPose pp;
    const Mesh surface = eo.original_pose ? ps[i].mesh : to_principal_axes(ps[i].mesh, &pp);
    const TetrahedralMesh tets = tetrahedralise(surface, to.tetrahedra);
    ExportOptions one = eo;
    if (ps.size() > 1) one.name = eo.name + "_" + std::to_string(i + 1);
    ExportReport r = write_abaqus_inp(tets, internal::numbered_path(path, i, ps.size()), one, to.abaqus);
    for (ExportedParticle& p : r.particles) {
      if (!eo.original_pose) {
        p.pose.rotation = pp.rotation.transpose();
        p.pose.translation = pp.translation * scale;
      }
      all.particles.push_back(p);
    }
    all.files.insert(all.files.end(), r.files.begin(), r.files.end());
    all.warnings.insert(all.warnings.end(), r.warnings.begin(), r.warnings.end());
  }
  return all;
}

/// VTK: meshes and clumps; clumps beside the meshes' file when both are given.
ExportReport write_vtk(const Ps& ps, const Cs& cs, const std::string& path, const ExportOptions& eo, const Eto&) {
  if (cs.empty()) return write_vtk_polydata(ps, path, eo);
  if (ps.empty()) return write_vtk_clumps(cs, path, eo);
  ExportReport all = write_vtk_polydata(ps, path, eo);
  const ExportReport c = write_vtk_clumps(cs, export_clumps_path(path), eo);
  all.particles.insert(all.particles.end(), c.particles.begin(), c.particles.end());
  all.files.insert(all.files.end(), c.files.begin(), c.files.end());
  all.warnings.insert(all.warnings.end(), c.warnings.begin(), c.warnings.end());
  return all;
}

const std::vector<ExportTarget>& registry() {
  // Captureless lambdas convert to ExportWriter; each adapts one writer of the per-engine headers.
  static const std::vector<ExportTarget> t = {
      {"yade-clumps", false, true, "_yade_clumps.txt", "YADE ymport.textClumps text (x y z r clumpId)",
       [](const Ps&, const Cs& c, const std::string& p, const ExportOptions& o, const Eto&) { return write_yade_text_clumps(c, p, o); }},
      {"yade-polyhedra", true, false, "_yade_polyhedra.txt", "YADE ymport.textPolyhedra text (convex Polyhedra)",
       [](const Ps& m, const Cs&, const std::string& p, const ExportOptions& o, const Eto&) { return write_yade_polyhedra(m, p, o); }},
      {"yade-potential-block", true, false, "_yade_potential_block.py", "YADE script of PotentialBlock bodies",
       [](const Ps& m, const Cs&, const std::string& p, const ExportOptions& o, const Eto& e) {
         return write_yade_potential_blocks(m, p, o, e.potential);
       }},
      {"yade-potential-particle", true, false, "_yade_potential_particle.py", "YADE script of PotentialParticle bodies",
       [](const Ps& m, const Cs&, const std::string& p, const ExportOptions& o, const Eto& e) {
         return write_yade_potential_particles(m, p, o, e.potential);
       }},
      {"yade-levelset", true, false, "_yade_levelset.py", "YADE script of LevelSet (LS-DEM) bodies and their distance grids",
       [](const Ps& m, const Cs&, const std::string& p, const ExportOptions& o, const Eto& e) {
         return write_yade_levelset(m, p, o, e.levelset);
       }},
      {"lammps", false, true, ".mol", "LAMMPS molecule file (rigid/small templates)",
       [](const Ps&, const Cs& c, const std::string& p, const ExportOptions& o, const Eto& e) {
         return write_lammps_molecules(c, p, o, e.lammps);
       }},
      {"liggghts", false, true, "_liggghts.txt", "LIGGGHTS multisphere templates",
       [](const Ps&, const Cs& c, const std::string& p, const ExportOptions& o, const Eto& e) {
         return write_liggghts_multisphere(c, p, o, e.liggghts);
       }},
      {"pfc", false, true, ".p3dat", "PFC3D clump template commands",
       [](const Ps&, const Cs& c, const std::string& p, const ExportOptions& o, const Eto&) { return write_pfc_clump_templates(c, p, o); }},
      {"edem", false, true, "_edem.csv", "EDEM multi-sphere template CSV",
       [](const Ps&, const Cs& c, const std::string& p, const ExportOptions& o, const Eto&) { return write_edem_csv(c, p, o); }},
      {"mercurydpm", false, true, "_mercurydpm", "MercuryDPM clump files (a directory)",
       [](const Ps&, const Cs& c, const std::string& p, const ExportOptions& o, const Eto&) { return write_mercurydpm_clumps(c, p, o); }},
      {"lmgc90", true, false, "_lmgc90.py", "LMGC90 pre-processor script of convex polyhedra",
       [](const Ps& m, const Cs&, const std::string& p, const ExportOptions& o, const Eto&) { return write_lmgc90_script(m, p, o); }},
      {"blazedem", true, false, ".POBJ", "BlazeDEM polyhedral particle file",
       [](const Ps& m, const Cs&, const std::string& p, const ExportOptions& o, const Eto&) { return write_blazedem_pobj(m, p, o); }},
      {"3dec", true, false, ".3ddat", "3DEC polyhedral block commands",
       [](const Ps& m, const Cs&, const std::string& p, const ExportOptions& o, const Eto&) { return write_3dec_blocks(m, p, o); }},
      {"abaqus", true, false, ".inp", "Abaqus/CalculiX input of tetrahedral elements (C3D4/C3D10)", write_abaqus},
      {"vtk", true, true, ".vtk", "VTK legacy PolyData (meshes, clump sphere points)", write_vtk},
  };
  return t;
}

} // namespace

const std::vector<ExportTarget>& export_targets() { return registry(); }

const ExportTarget* find_export_target(const std::string& name) {
  for (const ExportTarget& t : registry())
    if (t.name == name) return &t;
  return nullptr;
}

std::string export_target_names() {
  std::string s;
  for (const ExportTarget& t : registry()) s += (s.empty() ? "" : ", ") + t.name;
  return s;
}

const ExportTarget& export_target(const std::string& name) {
  const ExportTarget* t = find_export_target(name);
  if (t == nullptr) throw InvalidInputError("unknown export target '" + name + "' (known: " + export_target_names() + ")");
  return *t;
}

std::string export_clumps_path(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "_clumps" + p.extension().string())).string();
}

ExportReport write_export(const std::string& name, const ParticleSet& particles, const ClumpSet& clumps,
                          const std::string& path, const ExportOptions& options, const ExportTargetOptions& target_options) {
  const ExportTarget& t = export_target(name);
  if (!particles.empty() && !t.takes_meshes)
    throw InvalidInputError("export target " + t.name + " takes clumps (x,y,z,r spheres), not meshes");
  if (!clumps.empty() && !t.takes_clumps)
    throw InvalidInputError("export target " + t.name + " takes surface meshes, not clumps");
  if (particles.empty() && clumps.empty()) throw InvalidInputError("export target " + t.name + ": nothing to write");
  return t.write(particles, clumps, path, options, target_options);
}

} // namespace grainshape
