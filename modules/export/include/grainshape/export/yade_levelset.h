#pragma once
/// \file yade_levelset.h
/// YADE level-set bodies for LS-DEM (Kawamoto et al. 2016; YADE's `LevelSet` shape, Duriez & Galusinski
/// 2021, checked against YADE 2023.02a; thesis §7.3.4). Each grain is written in its principal frame at
/// its centroid (YADE requires the level set's local frame to be centred and inertial: its
/// `LevelSet::init` reports an error otherwise) as a signed distance grid (signed_distance_grid.h:
/// exact distances, negative inside) and a Python loader that builds the bodies with
/// `utils.levelSetBody(grid=RegularGrid(...), distField=..., nSurfNodes=...)`. YADE places the surface
/// nodes itself, by ray tracing the trilinear zero level set from the centroid along `nSurfNodes` spiral
/// directions (`nodesPath = 2`); the writer chooses their number. Mass properties: YADE integrates the
/// grid by voxels (yade_levelset_grid_properties reproduces it); with `exact=True` (the default) the
/// loader replaces its mass and principal inertia with the mesh's (divergence theorem).

#include "grainshape/core/mesh.h"
#include "grainshape/core/signed_distance_grid.h"
#include "grainshape/export/export_options.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace grainshape {

struct YadeLevelSetOptions {
  /// The grid, in the written file's length units (ExportOptions::output_unit): spacing h, or when
  /// spacing ≤ 0, h = d_eq / cells_per_d_eq; padding cells beyond the grain's bounding box.
  SignedDistanceGridOptions grid;
  /// YADE's `nSurfNodes`. 0 = automatic: about one node per h² of surface, ⌈A / h²⌉, at least 102 (so
  /// that a grain of 20 cells per d_eq gets ~1,300 nodes).
  int surface_nodes = 0;
  /// YADE's `nodesPath`: 2 = spiral directions (any count), 1 = rectangular θ–φ partition (needs
  /// surface_nodes = k² + 2).
  int nodes_path = 2;
  /// YADE's `smearCoeff` (its default 1.5): the voxel volume integration smears the surface over
  /// √3/2·h / smear_coeff; ≤ 0 disables smearing (YADE's convention).
  double smear_coeff = 1.5;
};

/// The volume, centroid and geometric inertia (unit density) of a level set as YADE 2023.02's
/// `LevelSet::init` computes them: a voxel counts by its lowest-corner value φ (weight H_ε(−φ), the
/// smeared Heaviside of Kawamoto et al. 2016 eq. 3 within ε = √3/2·h / smear_coeff of the surface, 1
/// inside, 0 outside) and sits at its cell centre. So the centroid is biased by about h/2 along each axis
/// and the errors fall with h (validation/levelset_convergence.cpp).
struct LevelSetGridProperties {
  double volume = 0;                                  ///< length³
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero(); ///< length, grid frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< ∫(|r|²I − r rᵀ) dV about the centroid, length⁵
};
/// \throw InvalidInputError when the grid has fewer than 2 points along an axis or no inside voxel.
LevelSetGridProperties yade_levelset_grid_properties(const SignedDistanceGrid& grid, double smear_coeff = 1.5);

/// One written grain.
struct YadeLevelSetGrain {
  std::string name;
  SignedDistanceGrid grid; ///< in the written (principal) frame, output units
  int surface_nodes = 0;
  int nodes_path = 2;
  double smear_coeff = 1.5;
  double volume = 0, mass = 0;                                 ///< of the mesh
  Eigen::Vector3d principal_moments = Eigen::Vector3d::Zero(); ///< of the mesh, mass·length²
  ExportPose pose;                                             ///< back to the original frame
};

/// The grains as write_yade_levelset writes them (grids and report entries), without writing.
/// Warnings: the centroid lies outside the grain (YADE ray-traces the surface nodes from it).
/// \throw InvalidInputError (options, empty set, surface_nodes or nodes_path out of range), TopologyError
/// (open or inward mesh), as signed_distance_grid.
std::vector<YadeLevelSetGrain> yade_levelset_grains(const ParticleSet& particles, const ExportOptions& options,
                                                    const YadeLevelSetOptions& levelset,
                                                    std::vector<std::string>* warnings = nullptr);

/// Write `path` (the Python loader, run by `yade script.py` or exec'd from a user's script) and
/// `<path without .py>.lsgrid` (the grids: per grain a line `grain NAME nx ny nz`, `origin x y z`,
/// `spacing h`, then nx·ny·nz values, x slowest). The loader defines `grainshape_levelsets` and
/// `grainshape_add_levelsets(material=None, place=True, exact=True)`, which appends every grain (at its
/// original pose when place) and returns the body ids; it calls it once at the end unless
/// `GRAINSHAPE_NO_AUTO` is defined before it runs. The report's elements are the grid points.
/// \throw as yade_levelset_grains; IOError (writing).
ExportReport write_yade_levelset(const ParticleSet& particles, const std::string& path, const ExportOptions& options,
                                 const YadeLevelSetOptions& levelset = {});

/// The grid file next to a loader script: `<path without .py>.lsgrid`.
std::string yade_levelset_grid_path(const std::string& script_path);

/// Read back what write_yade_levelset wrote (the script's templates and the grid file).
/// \throw IOError naming the file and line when malformed.
std::vector<YadeLevelSetGrain> read_yade_levelset(const std::string& script_path);

} // namespace grainshape
