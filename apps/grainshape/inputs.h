#pragma once
/// \file inputs.h
/// One loader for every command that reads particles: imaging::load_particles (load_particles.h, the
/// library's loader) plus, per particle, its provenance as a small JSON object for the reports. What a path is follows from its extension (and,
/// for .ply, its header):
///
/// | input | extensions | particles | info key |
/// |---|---|---|---|
/// | surface mesh | .stl .obj .ply (with faces) .off and the assimp formats | each mesh of the file | — |
/// | labelled image | .tif .tiff .mhd .mha .nrrd .nhdr, a folder of TIFF slices | one per label, "label N" | "image" |
/// | tetrahedral mesh | .msh .inp .vtk .vtu | one per body (region, then connected part) | "tet_mesh" |
/// | point cloud | .xyz .pwn, .ply without faces | one, the reconstructed surface | "point_cloud" |
///
/// Images, tetrahedral meshes and point clouds are read by the imaging module (load_particles.h). The JSON
/// entries are documented in docs/cli.md.
///
/// Usage (e.g. in a new command):
/// ```
/// InputOptions in;                  // defaults, or add_input_options(cmd, in) before parsing
/// LoadedInput l = load_input(path, in); // throws grainshape::Error (message starts with the path)
/// for (std::size_t i = 0; i < l.particles.size(); ++i) { ... l.particles[i] ...; l.info[i] ... }
/// ```

#include "grainshape/core/mesh.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace grainshape::cli {

/// The options of the non-mesh inputs (ignored for surface meshes).
struct InputOptions {
  std::vector<double> voxel_size;    ///< images: 1 value (isotropic) or 3 (x y z); empty = the file's
  std::int64_t min_voxels = 1;       ///< images: skip labels with fewer voxels
  std::vector<std::uint32_t> labels; ///< images: only these labels (empty = all)
  std::string surface = "smooth";    ///< images: smooth | thin_plate | staircase (imaging::SurfaceMethod)
  std::string reconstruction = "advancing_front"; ///< point clouds: advancing_front | hull
  int neighbours = 18;               ///< point clouds: k for normal estimation and orientation
  /// XYZ point clouds: where the normals are: "auto" (a header comment's nx ny nz, else columns 4-6 of
  /// 6-column files unless they hold colours), "none", or the 1-based column of nx (ny, nz follow).
  std::string xyz_normals = "auto";
  /// Drop vertices in no face from every particle, with a warning line per particle: they are not part
  /// of the surface, yet they would enter its bounding box, hull and boxes (info/characterise keep them
  /// to report them and analyse the surface without them).
  bool drop_isolated_vertices = true;
};

/// Prints each reader warning as "grainshape: warning: <message>" on stderr (the message starts with the path).
void print_read_warnings(const std::vector<std::string>& warnings);

enum class InputKind { Mesh, Image, TetMesh, PointCloud };

/// What `path` would be read as (opens .ply files to look at the header).
InputKind input_kind(const std::string& path);

struct LoadedInput {
  InputKind kind = InputKind::Mesh;
  ParticleSet particles;                     ///< source = path
  std::string info_key;                      ///< "image", "tet_mesh", "point_cloud"; empty for meshes
  std::vector<nlohmann::ordered_json> info;  ///< per particle (empty for meshes)
};

/// Read `path` as input_kind() says. Never returns an empty set.
/// \throw grainshape::Error (IOError, InvalidInputError, TopologyError, SolverError) whose message starts
///        with the path; InvalidInputError for a bad option value (--voxel-size count, --reconstruction).
LoadedInput load_input(const std::string& path, const InputOptions& options);

/// Registers --voxel-size (or `voxel_size_flag`, e.g. "--image-voxel-size" where --voxel-size is taken),
/// --min-voxels, --labels, --surface (or `surface_flag`), --reconstruction and --neighbours on `cmd`.
void add_input_options(CLI::App* cmd, InputOptions& options, const std::string& voxel_size_flag = "--voxel-size",
                       const std::string& surface_flag = "--surface");

/// Option validators that reject NaN: CLI11's PositiveNumber, NonNegativeNumber and Range accept it (every
/// comparison with NaN is false), so `--obb-tolerance nan` would pass the command line. A bad value is a
/// usage error (exit 1) with the option named.
CLI::Validator finite_positive();                   ///< a finite number > 0
/// A finite number in [lo, hi]; lo_open / hi_open exclude that end.
CLI::Validator finite_range(double lo, double hi, bool lo_open = false, bool hi_open = false);

} // namespace grainshape::cli
