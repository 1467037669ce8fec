#pragma once
/// \file targets.h
/// The export targets by name: one registry of every DEM/FEM format the module writes (name, the kinds
/// of input it takes, the default file suffix, its writer) and one call, write_export, that writes a
/// batch of particles or clumps for a target by name. The writers themselves are in the per-engine
/// headers (yade.h, lammps.h, …, abaqus.h); this is what a command line, a batch runner or a Python
/// binding needs to offer "--to TARGET" without a dispatch table of its own (docs/export.md, "Target registry").

#include "grainshape/clump/clump.h"
#include "grainshape/core/mesh.h"
#include "grainshape/export/abaqus.h"
#include "grainshape/export/export_options.h"
#include "grainshape/export/lammps.h"
#include "grainshape/export/liggghts.h"
#include "grainshape/export/tetrahedral_mesh.h"
#include "grainshape/export/yade.h"
#include "grainshape/export/yade_levelset.h"

#include <string>
#include <vector>

namespace grainshape {

/// The options of the writers that take more than ExportOptions; each target uses its own part.
struct ExportTargetOptions {
  AbaqusOptions abaqus;             ///< abaqus: element type and *ELASTIC
  TetrahedralMeshOptions tetrahedra; ///< abaqus: the Mesh_3 tetrahedralisation of each particle
  PotentialShapeOptions potential;  ///< yade-potential-block, yade-potential-particle
  YadeLevelSetOptions levelset;     ///< yade-levelset: grid spacing, surface nodes, smearing
  LammpsOptions lammps;             ///< lammps
  LiggghtsOptions liggghts;         ///< liggghts
};

/// A writer of the registry: meshes and clumps (one of them empty unless the target takes both) to `path`.
using ExportWriter = ExportReport (*)(const ParticleSet& particles, const ClumpSet& clumps, const std::string& path,
                                      const ExportOptions& options, const ExportTargetOptions& target_options);

struct ExportTarget {
  std::string name;        ///< the target's name, e.g. "yade-clumps" (the CLI's --to)
  bool takes_meshes = false; ///< accepts closed surface meshes (particles)
  bool takes_clumps = false; ///< accepts clumps (x,y,z,r spheres)
  /// Default output name after the input's stem: `<stem><suffix>` (a directory for mercurydpm).
  std::string suffix;
  std::string description; ///< the engine and its file format, one line
  ExportWriter write = nullptr;
};

/// Every target, in the documented order (docs/export.md): yade-clumps, yade-polyhedra,
/// yade-potential-block, yade-potential-particle, yade-levelset, lammps, liggghts, pfc, edem, mercurydpm, lmgc90,
/// blazedem, 3dec, abaqus, vtk.
const std::vector<ExportTarget>& export_targets();

/// The target of that name, or nullptr.
const ExportTarget* find_export_target(const std::string& name);

/// The target of that name. \throw InvalidInputError naming the known targets.
const ExportTarget& export_target(const std::string& name);

/// The names of export_targets() joined by ", " (for usage messages).
std::string export_target_names();

/// Where write_export puts the clumps of a target that takes both kinds (vtk) when meshes are written
/// too: `<stem>_clumps<ext>` next to `path`.
std::string export_clumps_path(const std::string& path);

/// Write `particles` and `clumps` for the target `name`:
/// - the per-engine writer with `options` (units, density, pose convention, names; export_options.h);
/// - abaqus: each particle tetrahedralised (target_options.tetrahedra) in its principal frame at its
///   centroid unless options.original_pose, one .inp per particle (`<stem>_<k><ext>` for several, names
///   `<name>_<k>`), and the report's pose mapping the principal frame back (x_original = R·x + t, output
///   units), as the other writers report it;
/// - vtk: meshes as PolyData to `path`, clumps as sphere points to `path`, or to export_clumps_path(path)
///   when there are meshes as well (the report lists the meshes first).
/// \throw InvalidInputError for an unknown target, a kind of input the target does not take, or nothing
/// to write; otherwise as the target's writer (InvalidInputError, TopologyError, SolverError, IOError).
ExportReport write_export(const std::string& name, const ParticleSet& particles, const ClumpSet& clumps,
                          const std::string& path, const ExportOptions& options,
                          const ExportTargetOptions& target_options = {});

} // namespace grainshape
